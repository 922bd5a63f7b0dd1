#pragma once
// One exception type for bad input and failed operations: the message is meant for the user
// and names the file and the line or byte offset where that applies.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace dynalabel {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when a long operation stops because its caller asked it to.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

[[noreturn]] void fail(const std::string& what);
[[noreturn]] void failInFile(const std::string& file, const std::string& what);
[[noreturn]] void failAtLine(const std::string& file, std::size_t line, const std::string& what);
[[noreturn]] void failAtOffset(const std::string& file, std::size_t offset,
                               const std::string& what);

}  // namespace dynalabel
