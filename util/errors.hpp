#pragma once
// Error kinds shared by the whole suite. bench_all maps InputError (and its
// InfeasibleError) to exit code 2, every other exception to exit code 1.
#include <stdexcept>
#include <string>

namespace uavvlc {

// Bad user input: the message names the field and the allowed range.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Valid input whose physics cannot serve any GU (detected before planning).
struct InfeasibleError : InputError {
  using InputError::InputError;
};

}  // namespace uavvlc
