/* fmu_smoke: a plain-C FMI 2.0 co-simulation driver for portability runs. It is compiled
 * on the system under test (tools/old_glibc.sh builds it inside a Debian 11 root with
 * glibc 2.31, and on the build machine), so it needs nothing but libc and libdl, and it
 * reads the unzipped FMU's modelDescription.xml by plain string scanning (the FMUs of
 * this project write one ScalarVariable element per line).
 *
 *   fmu_smoke FMU_DIR [--stop T] [--step H] [--real NAME=VALUE]... [--string NAME=VALUE]...
 *
 * What it exercises, because that is what breaks when a binary meets an older glibc:
 * loading (symbol versions), libm, file I/O (the String parameters may name a resource
 * file), thread-local and once-only initialisation, exceptions thrown and caught inside
 * the FMU (the refused calls below), and threads. It checks
 *   - a wrong GUID is refused;
 *   - the run over [0, T] in steps of H completes;
 *   - serialize at T/2 and continue; deserialize into a fresh instance and continue:
 *     bitwise the same;
 *   - two instances stepped in two threads: bitwise the same as the sequential run;
 *   - a NaN set on a Real input is refused with fmi2Error and a message, and the
 *     instance can still be freed.
 * It prints the final Real outputs as name=value lines (%.17g) for comparison between
 * systems, and exits non-zero on the first failed check. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

enum { MAX_VARIABLES = 4096, MAX_STRINGS = 16 };

typedef struct {
  char name[256];
  fmi2ValueReference reference;
  int isRealOutput;
  int isRealInput;
} Variable;

typedef struct {
  char identifier[256];
  char guid[256];
  char binary[8192];
  char resources[8192];
  Variable variables[MAX_VARIABLES];
  int variableCount;
  const char* stringNames[MAX_STRINGS];
  const char* stringValues[MAX_STRINGS];
  int stringCount;
  const char* realNames[MAX_STRINGS];
  double realValues[MAX_STRINGS];
  int realCount;
  double stopTime;
  double stepSize;
  void* library;
} Fmu;

static void fail(const char* format, ...) {
  va_list args;
  va_start(args, format);
  fprintf(stderr, "fmu_smoke: FAILED: ");
  vfprintf(stderr, format, args);
  fprintf(stderr, "\n");
  va_end(args);
  exit(1);
}

static int messagesLogged = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
  (void)env;
  (void)status;
  __atomic_add_fetch(&messagesLogged, 1, __ATOMIC_SEQ_CST);
  char text[2048] = "";
  va_list args;
  va_start(args, message);
  if (message) vsnprintf(text, sizeof text, message, args);
  va_end(args);
  fprintf(stderr, "  [%s/%s] %s\n", instance ? instance : "?", category ? category : "?", text);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* Copies the value of attribute NAME="..." found in [begin, end) into out. */
static int attribute(const char* begin, const char* end, const char* name, char* out, size_t size) {
  char key[64];
  snprintf(key, sizeof key, " %s=\"", name);
  const char* at = strstr(begin, key);
  if (!at || at >= end) return 0;
  at += strlen(key);
  const char* close = strchr(at, '"');
  if (!close || close > end || (size_t)(close - at) >= size) return 0;
  memcpy(out, at, (size_t)(close - at));
  out[close - at] = '\0';
  return 1;
}

static char* readFile(const char* path) {
  FILE* file = fopen(path, "rb");
  if (!file) fail("cannot open %s", path);
  fseek(file, 0, SEEK_END);
  const long size = ftell(file);
  fseek(file, 0, SEEK_SET);
  char* text = calloc((size_t)size + 1, 1);
  if (!text || fread(text, 1, (size_t)size, file) != (size_t)size) fail("cannot read %s", path);
  fclose(file);
  return text;
}

static void readDescription(Fmu* fmu, const char* relativeDirectory) {
  char directory[4096];
  if (!realpath(relativeDirectory, directory)) fail("no such directory %s", relativeDirectory);
  char path[4096 + 32];
  snprintf(path, sizeof path, "%s/modelDescription.xml", directory);
  char* text = readFile(path);
  const char* end = text + strlen(text);
  if (!attribute(text, end, "guid", fmu->guid, sizeof fmu->guid)) fail("no guid in %s", path);
  const char* cosim = strstr(text, "<CoSimulation");
  if (!cosim || !attribute(cosim, end, "modelIdentifier", fmu->identifier, sizeof fmu->identifier))
    fail("no CoSimulation modelIdentifier in %s", path);
  for (const char* at = strstr(text, "<ScalarVariable"); at; at = strstr(at + 1, "<ScalarVariable")) {
    const char* close = strstr(at, "</ScalarVariable>");
    const char* next = close ? close : end;
    if (fmu->variableCount == MAX_VARIABLES) fail("more than %d variables", MAX_VARIABLES);
    Variable* v = &fmu->variables[fmu->variableCount];
    char reference[32] = "", causality[32] = "local";
    attribute(at, next, "name", v->name, sizeof v->name);
    attribute(at, next, "valueReference", reference, sizeof reference);
    attribute(at, next, "causality", causality, sizeof causality);
    const char* real = strstr(at, "<Real");
    const int isReal = real && real < next;
    v->reference = (fmi2ValueReference)strtoul(reference, NULL, 10);
    v->isRealOutput = isReal && strcmp(causality, "output") == 0;
    v->isRealInput = isReal && strcmp(causality, "input") == 0;
    ++fmu->variableCount;
  }
  free(text);
  snprintf(fmu->binary, sizeof fmu->binary, "%s/binaries/linux64/%s.so", directory, fmu->identifier);
  snprintf(fmu->resources, sizeof fmu->resources, "file://%s/resources", directory);
}

/* dlsym gives an object pointer; ISO C converts it to a function pointer only bytewise
 * (POSIX guarantees the representations agree), then between function pointer types. */
typedef void (*AnyFunction)(void);
static AnyFunction symbol(const Fmu* fmu, const char* name) {
  void* address = dlsym(fmu->library, name);
  if (!address) fail("%s: missing %s", fmu->binary, name);
  AnyFunction function;
  memcpy(&function, &address, sizeof function);
  return function;
}
#define FMI(fmu, name) ((name##TYPE*)symbol((fmu), #name))

static fmi2Component instantiate(const Fmu* fmu, const char* name, const char* guid) {
  return FMI(fmu, fmi2Instantiate)(name, fmi2CoSimulation, guid, fmu->resources, &callbacks, fmi2False, fmi2False);
}

static void expectOk(fmi2Status status, const char* what) {
  if (status != fmi2OK && status != fmi2Warning) fail("%s returned status %d", what, (int)status);
}

static fmi2ValueReference referenceOf(const Fmu* fmu, const char* name) {
  for (int k = 0; k < fmu->variableCount; ++k)
    if (strcmp(fmu->variables[k].name, name) == 0) return fmu->variables[k].reference;
  fail("no variable named %s", name);
  return 0;
}

/* Instantiates, sets the parameters given, initialises at t = 0. */
static fmi2Component start(const Fmu* fmu, const char* name) {
  fmi2Component c = instantiate(fmu, name, fmu->guid);
  if (!c) fail("fmi2Instantiate(%s) returned NULL", name);
  for (int i = 0; i < fmu->realCount; ++i) {
    const fmi2ValueReference reference = referenceOf(fmu, fmu->realNames[i]);
    expectOk(FMI(fmu, fmi2SetReal)(c, &reference, 1, &fmu->realValues[i]), "fmi2SetReal");
  }
  for (int i = 0; i < fmu->stringCount; ++i) {
    const fmi2ValueReference reference = referenceOf(fmu, fmu->stringNames[i]);
    expectOk(FMI(fmu, fmi2SetString)(c, &reference, 1, &fmu->stringValues[i]), "fmi2SetString");
  }
  expectOk(FMI(fmu, fmi2SetupExperiment)(c, fmi2False, 0.0, 0.0, fmi2True, fmu->stopTime), "fmi2SetupExperiment");
  expectOk(FMI(fmu, fmi2EnterInitializationMode)(c), "fmi2EnterInitializationMode");
  expectOk(FMI(fmu, fmi2ExitInitializationMode)(c), "fmi2ExitInitializationMode");
  return c;
}

static void stepFromTo(const Fmu* fmu, fmi2Component c, long firstStep, long lastStep) {
  for (long k = firstStep; k < lastStep; ++k)
    expectOk(FMI(fmu, fmi2DoStep)(c, (double)k * fmu->stepSize, fmu->stepSize, fmi2True), "fmi2DoStep");
}

static long stepCount(const Fmu* fmu) { return lround(fmu->stopTime / fmu->stepSize); }

/* The Real outputs, in description order. */
static void readOutputs(const Fmu* fmu, fmi2Component c, double* values) {
  int n = 0;
  for (int k = 0; k < fmu->variableCount; ++k)
    if (fmu->variables[k].isRealOutput)
      expectOk(FMI(fmu, fmi2GetReal)(c, &fmu->variables[k].reference, 1, &values[n++]), "fmi2GetReal");
}

static void finish(const Fmu* fmu, fmi2Component c) {
  expectOk(FMI(fmu, fmi2Terminate)(c), "fmi2Terminate");
  FMI(fmu, fmi2FreeInstance)(c);
}

static void fullRun(const Fmu* fmu, const char* name, double* outputs) {
  fmi2Component c = start(fmu, name);
  stepFromTo(fmu, c, 0, stepCount(fmu));
  readOutputs(fmu, c, outputs);
  finish(fmu, c);
}

typedef struct {
  const Fmu* fmu;
  char name[32];
  double outputs[MAX_VARIABLES];
} ThreadRun;

static void* threadMain(void* argument) {
  ThreadRun* run = argument;
  fullRun(run->fmu, run->name, run->outputs);
  return NULL;
}

static int outputCount(const Fmu* fmu) {
  int n = 0;
  for (int k = 0; k < fmu->variableCount; ++k) n += fmu->variables[k].isRealOutput;
  return n;
}

static void expectSame(const Fmu* fmu, const double* expected, const double* actual, const char* what) {
  int n = 0;
  for (int k = 0; k < fmu->variableCount; ++k) {
    if (!fmu->variables[k].isRealOutput) continue;
    if (memcmp(&expected[n], &actual[n], sizeof(double)) != 0)
      fail("%s: %s = %.17g, reference %.17g", what, fmu->variables[k].name, actual[n], expected[n]);
    ++n;
  }
  printf("ok: %s (%d outputs bitwise equal)\n", what, n);
}

int main(int argc, char** argv) {
  static Fmu fmu;
  if (argc < 2) {
    fprintf(stderr, "usage: fmu_smoke FMU_DIR [--stop T] [--step H] [--real NAME=VALUE]... [--string NAME=VALUE]...\n");
    return 2;
  }
  fmu.stopTime = 0.1;
  fmu.stepSize = 1e-3;
  for (int i = 2; i < argc; ++i) {
    if (strcmp(argv[i], "--stop") == 0 && i + 1 < argc) fmu.stopTime = atof(argv[++i]);
    else if (strcmp(argv[i], "--step") == 0 && i + 1 < argc) fmu.stepSize = atof(argv[++i]);
    else if (strcmp(argv[i], "--real") == 0 && i + 1 < argc && fmu.realCount < MAX_STRINGS) {
      char* assignment = argv[++i];
      char* equals = strchr(assignment, '=');
      if (!equals) fail("--real %s: expected NAME=VALUE", assignment);
      *equals = '\0';
      fmu.realNames[fmu.realCount] = assignment;
      fmu.realValues[fmu.realCount++] = atof(equals + 1);
    } else if (strcmp(argv[i], "--string") == 0 && i + 1 < argc && fmu.stringCount < MAX_STRINGS) {
      char* assignment = argv[++i];
      char* equals = strchr(assignment, '=');
      if (!equals) fail("--string %s: expected NAME=VALUE", assignment);
      *equals = '\0';
      fmu.stringNames[fmu.stringCount] = assignment;
      fmu.stringValues[fmu.stringCount++] = equals + 1;
    } else {
      fail("unknown argument %s", argv[i]);
    }
  }
  readDescription(&fmu, argv[1]);
  fmu.library = dlopen(fmu.binary, RTLD_NOW | RTLD_LOCAL);
  if (!fmu.library) fail("dlopen: %s", dlerror());
  printf("loaded %s (fmi %s, %d variables, %d Real outputs)\n", fmu.binary, FMI(&fmu, fmi2GetVersion)(),
         fmu.variableCount, outputCount(&fmu));

  if (instantiate(&fmu, "wrongGuid", "{00000000-0000-0000-0000-000000000000}") != NULL)
    fail("an instance with a wrong GUID was created");
  printf("ok: wrong GUID refused\n");

  static double sequential[MAX_VARIABLES], restored[MAX_VARIABLES];
  fullRun(&fmu, "sequential", sequential);
  printf("ok: %ld steps of %g s\n", stepCount(&fmu), fmu.stepSize);

  /* Serialize halfway, restore into a fresh instance, continue. */
  const long half = stepCount(&fmu) / 2;
  fmi2Component first = start(&fmu, "serializing");
  stepFromTo(&fmu, first, 0, half);
  fmi2FMUstate state = NULL;
  size_t size = 0;
  expectOk(FMI(&fmu, fmi2GetFMUstate)(first, &state), "fmi2GetFMUstate");
  expectOk(FMI(&fmu, fmi2SerializedFMUstateSize)(first, state, &size), "fmi2SerializedFMUstateSize");
  char* bytes = malloc(size);
  expectOk(FMI(&fmu, fmi2SerializeFMUstate)(first, state, bytes, size), "fmi2SerializeFMUstate");
  expectOk(FMI(&fmu, fmi2FreeFMUstate)(first, &state), "fmi2FreeFMUstate");
  /* Taking a state may restart the FMU's integrator there (ours does, so that a restored
   * copy continues identically): the reference is this instance's own continuation. */
  static double continued[MAX_VARIABLES];
  stepFromTo(&fmu, first, half, stepCount(&fmu));
  readOutputs(&fmu, first, continued);
  finish(&fmu, first);
  fmi2Component second = start(&fmu, "restored");
  fmi2FMUstate copy = NULL;
  expectOk(FMI(&fmu, fmi2DeSerializeFMUstate)(second, bytes, size, &copy), "fmi2DeSerializeFMUstate");
  expectOk(FMI(&fmu, fmi2SetFMUstate)(second, copy), "fmi2SetFMUstate");
  expectOk(FMI(&fmu, fmi2FreeFMUstate)(second, &copy), "fmi2FreeFMUstate");
  free(bytes);
  stepFromTo(&fmu, second, half, stepCount(&fmu));
  readOutputs(&fmu, second, restored);
  finish(&fmu, second);
  char what[64];
  snprintf(what, sizeof what, "state of %zu bytes restored in a fresh instance", size);
  expectSame(&fmu, continued, restored, what);

  static ThreadRun runs[2];
  pthread_t threads[2];
  for (int t = 0; t < 2; ++t) {
    runs[t].fmu = &fmu;
    snprintf(runs[t].name, sizeof runs[t].name, "thread%d", t);
    if (pthread_create(&threads[t], NULL, threadMain, &runs[t]) != 0) fail("pthread_create");
  }
  for (int t = 0; t < 2; ++t) {
    pthread_join(threads[t], NULL);
    expectSame(&fmu, sequential, runs[t].outputs, runs[t].name);
  }

  for (int k = 0; k < fmu.variableCount; ++k) {
    if (!fmu.variables[k].isRealInput) continue;
    fmi2Component c = start(&fmu, "nanInput");
    const double nan = NAN;
    const int before = messagesLogged;
    if (FMI(&fmu, fmi2SetReal)(c, &fmu.variables[k].reference, 1, &nan) != fmi2Error)
      fail("NaN on input %s was not refused with fmi2Error", fmu.variables[k].name);
    if (messagesLogged == before) fail("NaN on input %s was refused without a message", fmu.variables[k].name);
    FMI(&fmu, fmi2FreeInstance)(c);
    printf("ok: NaN on input %s refused with a message\n", fmu.variables[k].name);
    break;
  }

  int n = 0;
  for (int k = 0; k < fmu.variableCount; ++k)
    if (fmu.variables[k].isRealOutput) printf("output %s=%.17g\n", fmu.variables[k].name, sequential[n++]);
  dlclose(fmu.library);
  return 0;
}
