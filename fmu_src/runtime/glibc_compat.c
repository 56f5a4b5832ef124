/* Lets an FMU built on a new distribution load on glibc 2.28 (RHEL 8 and its rebuilds,
 * the oldest Linux that system simulators still support), the floor `fmumaster check`
 * audits with --max-glibc.
 *
 * Why it is needed: the FMU links libstdc++ and libgcc statically so that it depends on
 * nothing but the C library, but their archives and our own calls were compiled against
 * this machine's glibc (2.36 on Debian 12) and name symbol versions that older glibcs do
 * not have: exp/log/pow@2.29, __libc_single_threaded@2.32, fstat64/stat/lstat@2.33, the
 * pthread functions that moved into libc at 2.34, hypot and _dl_find_object@2.35 and
 * arc4random@2.36. A host on glibc 2.28 refuses to dlopen such a binary.
 *
 * How: AddFmu.cmake links every FMU with -Wl,--wrap=NAME for each NAME below (the list
 * GP_GLIBC_COMPAT_WRAPPED there must match the __wrap_ functions here), which sends every
 * reference to NAME in every object and archive of the link to __wrap_NAME. Sanitizer
 * builds go without: they need libasan anyway, whose interceptors expect the default
 * symbol versions. Each wrapper
 * calls an implementation that glibc 2.28 already exported, bound to that old symbol
 * version with .symver. All of these old versions are still exported by new glibcs as
 * compatibility symbols, so the same binary runs on old and new systems alike.
 * The project's tests audit every FMU binary (tests/check/test_project_fmus.cpp runs
 * `fmumaster check`: newest GLIBC version at most 2.28) and load it under Debian 11's
 * glibc 2.31 (tools/old_glibc.sh); a new reference to a newer symbol fails the audit.
 *
 * This file is compiled without LTO: .symver directives must stay with the references
 * they rename. Everything here has hidden visibility; the version script exports fmi2*
 * only. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <elf.h>
#include <errno.h>
#include <link.h>
#include <pthread.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <sys/types.h>

#if !defined(__x86_64__) || !defined(__linux__)
#error "glibc_compat.c binds x86-64 GLIBC_2.2.5 symbol versions; port the version names first"
#endif

#define GP_HIDDEN __attribute__((visibility("hidden")))

/* Bind NAME_glibc225 to NAME@GLIBC_2.2.5, the first x86-64 glibc's version. */
#define GP_BIND_OLD(name) __asm__(".symver " #name "_glibc225, " #name "@GLIBC_2.2.5")

/* --- libm: glibc 2.29 gave exp, log and pow new versions without the SVID error
 * handling; hypot followed in 2.35. The old versions compute the same IEEE results
 * (the FMU never sets _LIB_VERSION), they only keep the historical errno wrappers. --- */
GP_BIND_OLD(exp);
GP_BIND_OLD(log);
GP_BIND_OLD(pow);
GP_BIND_OLD(hypot);
double exp_glibc225(double);
double log_glibc225(double);
double pow_glibc225(double, double);
double hypot_glibc225(double, double);
GP_HIDDEN double __wrap_exp(double x) { return exp_glibc225(x); }
GP_HIDDEN double __wrap_log(double x) { return log_glibc225(x); }
GP_HIDDEN double __wrap_pow(double x, double y) { return pow_glibc225(x, y); }
GP_HIDDEN double __wrap_hypot(double x, double y) { return hypot_glibc225(x, y); }

/* --- stat family: until 2.33 glibc exported only __xstat-style entry points taking a
 * structure version (_STAT_VER_LINUX = 1 on x86-64) and inlined stat() over them. --- */
enum { STAT_VERSION_LINUX = 1 };
GP_BIND_OLD(__xstat);
GP_BIND_OLD(__lxstat);
GP_BIND_OLD(__fxstat);
GP_BIND_OLD(__fxstat64);
int __xstat_glibc225(int, const char*, struct stat*);
int __lxstat_glibc225(int, const char*, struct stat*);
int __fxstat_glibc225(int, int, struct stat*);
int __fxstat64_glibc225(int, int, struct stat64*);
GP_HIDDEN int __wrap_stat(const char* path, struct stat* buf) {
  return __xstat_glibc225(STAT_VERSION_LINUX, path, buf);
}
GP_HIDDEN int __wrap_lstat(const char* path, struct stat* buf) {
  return __lxstat_glibc225(STAT_VERSION_LINUX, path, buf);
}
GP_HIDDEN int __wrap_fstat(int fd, struct stat* buf) { return __fxstat_glibc225(STAT_VERSION_LINUX, fd, buf); }
GP_HIDDEN int __wrap_fstat64(int fd, struct stat64* buf) {
  return __fxstat64_glibc225(STAT_VERSION_LINUX, fd, buf);
}

/* --- pthread: these lived in libpthread.so.0 until 2.34 moved them into libc with new
 * versions. The old versions are found by name and version wherever they are loaded,
 * which is why AddFmu.cmake keeps libpthread.so.0 (a part of glibc; an empty stub on
 * 2.34+) in the FMU's DT_NEEDED. --- */
GP_BIND_OLD(pthread_once);
GP_BIND_OLD(pthread_key_create);
GP_BIND_OLD(__pthread_key_create);
GP_BIND_OLD(pthread_key_delete);
GP_BIND_OLD(pthread_getspecific);
GP_BIND_OLD(pthread_setspecific);
GP_BIND_OLD(pthread_rwlock_rdlock);
GP_BIND_OLD(pthread_rwlock_wrlock);
GP_BIND_OLD(pthread_rwlock_unlock);
int pthread_once_glibc225(pthread_once_t*, void (*)(void));
int pthread_key_create_glibc225(pthread_key_t*, void (*)(void*));
int __pthread_key_create_glibc225(pthread_key_t*, void (*)(void*));
int pthread_key_delete_glibc225(pthread_key_t);
void* pthread_getspecific_glibc225(pthread_key_t);
int pthread_setspecific_glibc225(pthread_key_t, const void*);
int pthread_rwlock_rdlock_glibc225(pthread_rwlock_t*);
int pthread_rwlock_wrlock_glibc225(pthread_rwlock_t*);
int pthread_rwlock_unlock_glibc225(pthread_rwlock_t*);
GP_HIDDEN int __wrap_pthread_once(pthread_once_t* once, void (*init)(void)) {
  return pthread_once_glibc225(once, init);
}
GP_HIDDEN int __wrap_pthread_key_create(pthread_key_t* key, void (*destructor)(void*)) {
  return pthread_key_create_glibc225(key, destructor);
}
/* libstdc++ and libgcc test the address of this weak reference to learn whether threads
 * may exist; defining it makes them always take the thread-safe paths. */
GP_HIDDEN int __wrap___pthread_key_create(pthread_key_t* key, void (*destructor)(void*)) {
  return __pthread_key_create_glibc225(key, destructor);
}
GP_HIDDEN int __wrap_pthread_key_delete(pthread_key_t key) { return pthread_key_delete_glibc225(key); }
GP_HIDDEN void* __wrap_pthread_getspecific(pthread_key_t key) { return pthread_getspecific_glibc225(key); }
GP_HIDDEN int __wrap_pthread_setspecific(pthread_key_t key, const void* value) {
  return pthread_setspecific_glibc225(key, value);
}
GP_HIDDEN int __wrap_pthread_rwlock_rdlock(pthread_rwlock_t* lock) { return pthread_rwlock_rdlock_glibc225(lock); }
GP_HIDDEN int __wrap_pthread_rwlock_wrlock(pthread_rwlock_t* lock) { return pthread_rwlock_wrlock_glibc225(lock); }
GP_HIDDEN int __wrap_pthread_rwlock_unlock(pthread_rwlock_t* lock) { return pthread_rwlock_unlock_glibc225(lock); }

/* --- __libc_single_threaded (2.32): libstdc++ skips atomic reference counting while it
 * reads non-zero. Our own definition, always 0, binds those reads inside the FMU and
 * keeps every count atomic: correct for any host, whatever its threads. --- */
GP_HIDDEN char __libc_single_threaded = 0;

/* --- arc4random (2.36): std::random_device's default source, pulled into the link by
 * libstdc++'s archive layout although the FMU never draws random numbers. Same contract,
 * from the kernel's getrandom (glibc 2.25); it cannot fail, as arc4random cannot. --- */
GP_HIDDEN uint32_t __wrap_arc4random(void) {
  uint32_t value = 0;
  unsigned char* bytes = (unsigned char*)&value;
  size_t filled = 0;
  while (filled < sizeof value) {
    const ssize_t got = getrandom(bytes + filled, sizeof value - filled, 0);
    if (got > 0) filled += (size_t)got;
    else if (got < 0 && errno != EINTR) break; /* no kernel source: keep what we have */
  }
  return value;
}

/* --- _dl_find_object (2.35): libgcc's unwinder asks it for the PT_GNU_EH_FRAME of the
 * object containing a return address, for every frame an exception passes. Before 2.35
 * the unwinder walked dl_iterate_phdr (glibc 2.2.4) instead; this does the same walk.
 * On x86-64 the unwinder reads dlfo_eh_frame only (DLFO_STRUCT_HAS_EH_DBASE is 0). --- */
struct ObjectSearch {
  uintptr_t address;
  struct dl_find_object* result;
};

static int findObjectContaining(struct dl_phdr_info* info, size_t size, void* data) {
  (void)size;
  struct ObjectSearch* search = (struct ObjectSearch*)data;
  uintptr_t lowest = UINTPTR_MAX;
  uintptr_t highest = 0;
  int contains = 0;
  const ElfW(Phdr)* ehFrame = NULL;
  for (ElfW(Half) i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)* segment = &info->dlpi_phdr[i];
    if (segment->p_type == PT_LOAD) {
      const uintptr_t start = info->dlpi_addr + segment->p_vaddr;
      const uintptr_t end = start + segment->p_memsz;
      if (start < lowest) lowest = start;
      if (end > highest) highest = end;
      if (search->address >= start && search->address < end) contains = 1;
    } else if (segment->p_type == PT_GNU_EH_FRAME) {
      ehFrame = segment;
    }
  }
  if (!contains) return 0;
  search->result->dlfo_flags = 0;
  search->result->dlfo_map_start = (void*)lowest;
  search->result->dlfo_map_end = (void*)highest;
  search->result->dlfo_link_map = NULL;
  search->result->dlfo_eh_frame = ehFrame ? (void*)(info->dlpi_addr + ehFrame->p_vaddr) : NULL;
  return 1;
}

GP_HIDDEN int __wrap__dl_find_object(void* address, struct dl_find_object* result) {
  struct ObjectSearch search = {(uintptr_t)address, result};
  return dl_iterate_phdr(findObjectContaining, &search) == 1 ? 0 : -1;
}
