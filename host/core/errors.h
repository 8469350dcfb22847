#pragma once
// Typed errors. Every message says what is wrong and where, on one line:
//   "bunny.off: face 1204 repeats vertex 17"
// The command-line tool maps InputError to exit code 2 and anything else to exit code 1.
#include <stdexcept>
#include <string>

namespace sdm {

/// The user's input (a file, an argument, a mesh) cannot be used. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A mesh is readable but cannot be fitted (open, non-manifold, genus > 0, ...). Exit code 2.
class TopologyError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace sdm
