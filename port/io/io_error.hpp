// The one exception type of the port layer's file formats. Its message always
// names the file (or the source a string was read from) and what is wrong.
#pragma once

#include <stdexcept>
#include <string>

namespace artseg::io {

class IoError : public std::runtime_error {
 public:
  // "<path>: <problem>"
  IoError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace artseg::io
