// The output folder of one command: the library's (pourpack/output_folder.hpp,
// shared with the Python module), under the name the commands use.
#pragma once

#include "pourpack/output_folder.hpp"

namespace pourpack::cli {

using pourpack::OutputFolder;

}  // namespace pourpack::cli
