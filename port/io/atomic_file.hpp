// Whole-file reads and atomic whole-file writes (temporary name + rename), so a
// reader never sees a half-written file under its final name.
#pragma once

#include <string>
#include <vector>

namespace artseg::io {

// The bytes of the file; IoError if it cannot be opened or read.
std::vector<unsigned char> read_file_bytes(const std::string& path);
std::string read_file_text(const std::string& path);

// Writes `bytes` to `<path>.tmp-<pid>` and renames it to `path`. IoError naming
// the path if the folder is not writable or the disk is full; no temporary is left behind.
void write_file_atomic(const std::string& path, const void* bytes, size_t size);
void write_file_atomic(const std::string& path, const std::string& text);

// A name in the same folder as `path` for a temporary of it, unique to this process.
std::string temporary_name_for(const std::string& path);

// Creates the folder (and parents) if missing; IoError if that fails or it is not a folder.
void make_directories(const std::string& dir);

}  // namespace artseg::io
