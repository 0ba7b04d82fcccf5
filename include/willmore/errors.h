// The library's exceptions, one family: every error it reports to a caller
// is a willmore::Error with a one-line message that names the input and the
// problem, as the command line prints it.
//
//   InputError    a mesh (file or matrices) that cannot be used;
//   OptionsError  options that cannot be used together or are out of range;
//   SolverError   a solve that failed where it cannot go on.
//
// A solve that merely stops early (iteration or time limit, an interrupt)
// is not an error: its summary's termination says so.
#ifndef WILLMORE_ERRORS_H_
#define WILLMORE_ERRORS_H_

#include <stdexcept>

namespace willmore {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  using Error::Error;
};

class OptionsError : public Error {
 public:
  using Error::Error;
};

class SolverError : public Error {
 public:
  using Error::Error;
};

}  // namespace willmore

#endif  // WILLMORE_ERRORS_H_
