// Output files written under temporary names and renamed into place together
// at the end, so that a failure part-way leaves nothing under a final name.
#pragma once

#include <string>
#include <vector>

namespace artseg::io {

class StagedOutput {
 public:
  StagedOutput() = default;
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  // Removes every temporary that was staged but not committed.
  ~StagedOutput();

  // A temporary path beside final_path to write a file to; commit() renames it
  // to final_path (replacing a file there).
  std::string stage_file(const std::string& final_path);
  // A temporary folder (created) beside final_path to fill; commit() removes
  // the folder final_path and renames the temporary to it.
  std::string stage_folder(const std::string& final_path);
  // commit() removes path (a stale output of an earlier run), if it exists.
  void stage_removal(const std::string& path);

  // Applies the staged entries in the order they were staged. IoError naming
  // the path if one fails; the temporaries not yet renamed are removed.
  void commit();

 private:
  enum class Kind { kFile, kFolder, kRemoval };
  struct Entry {
    Kind kind;
    std::string temporary;
    std::string final_path;
  };
  void discard() noexcept;
  std::vector<Entry> entries_;
};

}  // namespace artseg::io
