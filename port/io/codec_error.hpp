// The exception of the byte-level codecs (inflate, deflate, PNG): a message
// that says what is wrong with the data, without a file name. png_image.cpp
// turns it into an IoError naming the file.
#pragma once

#include <stdexcept>
#include <string>

namespace artseg::io {

class CodecError : public std::runtime_error {
 public:
  explicit CodecError(const std::string& problem) : std::runtime_error(problem) {}
};

}  // namespace artseg::io
