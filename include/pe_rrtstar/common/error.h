#pragma once
/// \file
/// Exception types of the library.

#include <stdexcept>
#include <string>

namespace pe_rrtstar {

/// Input the library cannot use: a missing or corrupt file, a malformed line, a value out
/// of range. what() names the problem: the file, line, field or parameter, and the value.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pe_rrtstar
