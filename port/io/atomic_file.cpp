#include "io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "io/io_error.hpp"

namespace artseg::io {
namespace {

std::string errno_text(int error) { return std::strerror(error); }

// Closes the FILE on every path out of the function.
struct FileCloser {
  std::FILE* file = nullptr;
  ~FileCloser() {
    if (file != nullptr) std::fclose(file);
  }
};

}  // namespace

std::vector<unsigned char> read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path, "is a folder, not a file");
  FileCloser in{std::fopen(path.c_str(), "rb")};
  if (in.file == nullptr) throw IoError(path, "cannot open for reading: " + errno_text(errno));
  std::vector<unsigned char> bytes;
  unsigned char chunk[65536];
  for (;;) {
    const size_t got = std::fread(chunk, 1, sizeof chunk, in.file);
    bytes.insert(bytes.end(), chunk, chunk + got);
    if (got < sizeof chunk) break;
  }
  if (std::ferror(in.file) != 0) throw IoError(path, "read error: " + errno_text(errno));
  return bytes;
}

std::string read_file_text(const std::string& path) {
  const std::vector<unsigned char> bytes = read_file_bytes(path);
  return std::string(bytes.begin(), bytes.end());
}

std::string temporary_name_for(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

void write_file_atomic(const std::string& path, const void* bytes, size_t size) {
  const std::string temporary = temporary_name_for(path);
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (out == nullptr) throw IoError(path, "cannot create file for writing: " + errno_text(errno));
  const bool written = std::fwrite(bytes, 1, size, out) == size;
  const int write_errno = errno;
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw IoError(path, "write failed: " + errno_text(write_errno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temporary.c_str());
    throw IoError(path, "cannot rename temporary into place: " + errno_text(rename_errno));
  }
}

void write_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, text.data(), text.size());
}

void make_directories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create folder: " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) throw IoError(dir, "exists but is not a folder");
}

}  // namespace artseg::io
