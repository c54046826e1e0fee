#include "io/staged_output.hpp"

#include <filesystem>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace artseg::io {
namespace {

namespace fs = std::filesystem;

void remove_or_throw(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
  if (ec) throw IoError(path, "cannot remove: " + ec.message());
}

void rename_or_throw(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw IoError(to, "cannot rename the finished output into place: " + ec.message());
}

}  // namespace

StagedOutput::~StagedOutput() { discard(); }

std::string StagedOutput::stage_file(const std::string& final_path) {
  entries_.push_back({Kind::kFile, temporary_name_for(final_path), final_path});
  return entries_.back().temporary;
}

std::string StagedOutput::stage_folder(const std::string& final_path) {
  const std::string temporary = temporary_name_for(final_path);
  entries_.push_back({Kind::kFolder, temporary, final_path});
  make_directories(temporary);
  return temporary;
}

void StagedOutput::stage_removal(const std::string& path) { entries_.push_back({Kind::kRemoval, "", path}); }

void StagedOutput::commit() {
  try {
    for (Entry& entry : entries_) {
      switch (entry.kind) {
        case Kind::kRemoval:
          remove_or_throw(entry.final_path);
          break;
        case Kind::kFolder:
          remove_or_throw(entry.final_path);
          rename_or_throw(entry.temporary, entry.final_path);
          break;
        case Kind::kFile:
          std::error_code ec;
          if (fs::is_directory(entry.final_path, ec)) throw IoError(entry.final_path, "is a folder, not a file");
          rename_or_throw(entry.temporary, entry.final_path);
          break;
      }
      entry.temporary.clear();  // renamed: nothing left to discard
    }
  } catch (...) {
    discard();
    throw;
  }
  entries_.clear();
}

void StagedOutput::discard() noexcept {
  for (const Entry& entry : entries_) {
    if (entry.temporary.empty()) continue;
    std::error_code ignored;
    fs::remove_all(entry.temporary, ignored);
  }
  entries_.clear();
}

}  // namespace artseg::io
