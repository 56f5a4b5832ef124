// Test helper: writes zip archives, hostile ones included, with minizip's zip.h API.
#pragma once

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <minizip/zip.h>
#include <zlib.h>

namespace fmumaster::test {

class ZipWriter {
 public:
  explicit ZipWriter(const std::filesystem::path& file) : zip_(zipOpen64(file.c_str(), APPEND_STATUS_CREATE)) {
    if (!zip_) throw std::runtime_error("zipOpen64 failed for " + file.string());
  }

  // A normal entry; unixMode != 0 marks it as made on Unix with that st_mode (links!).
  void add(const std::string& name, const std::string& data, int level = Z_DEFAULT_COMPRESSION,
           unsigned unixMode = 0) {
    zip_fileinfo info{};
    const uLong madeBy = unixMode != 0 ? (3u << 8) | 20u : 20u;
    info.external_fa = static_cast<uLong>(unixMode) << 16;
    check(zipOpenNewFileInZip4_64(zip_.get(), name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr,
                                  level == 0 ? 0 : Z_DEFLATED, level, 0, -MAX_WBITS, DEF_MEM_LEVEL,
                                  Z_DEFAULT_STRATEGY, nullptr, 0, madeBy, 0, 1),
          "open entry");
    if (!data.empty()) check(zipWriteInFileInZip(zip_.get(), data.data(), static_cast<unsigned>(data.size())), "write");
    check(zipCloseFileInZip(zip_.get()), "close entry");
  }

  // An entry whose header claims `declaredSize` bytes while its deflate stream holds `data`.
  void addLying(const std::string& name, const std::string& data, std::uint64_t declaredSize) {
    const std::string raw = rawDeflate(data);
    zip_fileinfo info{};
    check(zipOpenNewFileInZip2_64(zip_.get(), name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED,
                                  Z_DEFAULT_COMPRESSION, 1, 1),
          "open raw entry");
    check(zipWriteInFileInZip(zip_.get(), raw.data(), static_cast<unsigned>(raw.size())), "write raw");
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size()));
    check(zipCloseFileInZipRaw64(zip_.get(), declaredSize, crc), "close raw entry");
  }

  void close() {
    if (zip_) check(zipClose(zip_.release(), nullptr), "close");
  }
  ~ZipWriter() {
    if (zip_) zipClose(zip_.release(), nullptr);
  }

 private:
  struct Closer {
    void operator()(std::remove_pointer_t<zipFile>* z) const noexcept { zipClose(z, nullptr); }
  };
  static void check(int rc, const char* what) {
    if (rc != ZIP_OK) throw std::runtime_error(std::string("zip writer: ") + what + " failed");
  }
  static std::string rawDeflate(const std::string& data) {
    z_stream s{};
    if (deflateInit2(&s, Z_BEST_COMPRESSION, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
      throw std::runtime_error("deflateInit2");
    }
    std::string out(deflateBound(&s, static_cast<uLong>(data.size())), '\0');
    s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    s.avail_in = static_cast<uInt>(data.size());
    s.next_out = reinterpret_cast<Bytef*>(out.data());
    s.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&s, Z_FINISH);
    out.resize(s.total_out);
    deflateEnd(&s);
    if (rc != Z_STREAM_END) throw std::runtime_error("deflate");
    return out;
  }
  std::unique_ptr<std::remove_pointer_t<zipFile>, Closer> zip_;
};

}  // namespace fmumaster::test
