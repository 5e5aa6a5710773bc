// The subcommands of the `pourpack` program. Each registers its options on the
// application and returns the exit status from its run function.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "options.hpp"

namespace pourpack::cli {

int run_generate(const GenerateArgs& args);

struct ValidateArgs {
    std::string dir;
    bool quiet = false;
};
void add_validate_options(CLI::App& cmd, ValidateArgs& args);
int run_validate(const ValidateArgs& args);

/// Progress on stderr, only when stderr is a terminal.
class Progress {
public:
    explicit Progress(bool enabled);
    void operator()(std::uint64_t placed, std::uint64_t attempts);
    void done();

private:
    bool enabled_;
    bool shown_ = false;
};

}  // namespace pourpack::cli
