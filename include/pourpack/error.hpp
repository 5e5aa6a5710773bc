// Errors that the library reports to its callers.
#pragma once

#include <stdexcept>
#include <string>

namespace pourpack {

/// Bad input from the user: an invalid parameter value, a malformed file, an
/// output folder that cannot be written. The command line turns it into a
/// one-line message and exit status 2. The message names the bad value.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace pourpack
