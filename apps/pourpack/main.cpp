// pourpack: dense random packings of discs by pouring, and their contact
// matrices. A thin command line over the library; see README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "pourpack/error.hpp"
#include "pourpack/version.hpp"

int main(int argc, char** argv) {
    using namespace pourpack::cli;
    CLI::App app{"pourpack: dense random packings of discs by pouring, with their contact matrices"};
    app.set_version_flag("--version", pourpack::version);
    app.require_subcommand(1);

    GenerateArgs generate;
    CLI::App* gen = app.add_subcommand("generate", "pour discs into a box and write the packing and its contacts");
    add_generate_options(*gen, generate);

    ValidateArgs validate;
    CLI::App* val = app.add_subcommand("validate", "check every invariant of a packing folder (exit 0 when all hold)");
    add_validate_options(*val, validate);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "pourpack: %s\n", e.what());
        return 2;
    }
    try {
        if (gen->parsed()) return run_generate(generate);
        if (val->parsed()) return run_validate(validate);
    } catch (const pourpack::InputError& e) {
        std::fprintf(stderr, "pourpack: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pourpack: error: %s\n", e.what());
        return 1;
    }
    return 1;
}
