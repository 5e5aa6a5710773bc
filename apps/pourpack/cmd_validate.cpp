#include <cstdio>
#include <filesystem>
#include <limits>

#include "commands.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/validate.hpp"

namespace pourpack::cli {

void add_validate_options(CLI::App& cmd, ValidateArgs& a) {
    cmd.add_option("dir", a.dir, "output folder of `pourpack generate`")->required();
    cmd.add_flag("--quiet", a.quiet, "print only failures");
}

int run_validate(const ValidateArgs& a) {
    namespace fs = std::filesystem;
    const fs::path dir(a.dir);
    if (!fs::is_directory(dir)) throw InputError("validate: '" + a.dir + "' is not a folder");
    nlohmann::json summary;
    try {
        summary = nlohmann::json::parse(io::read_text_file((dir / "summary.json").string()));
    } catch (const nlohmann::json::exception& e) {
        throw InputError("validate: " + (dir / "summary.json").string() + ": " + e.what());
    }
    const auto& par = summary.at("parameters");
    Packing packing;
    packing.box.width = par.at("width").get<double>();
    packing.box.height =
        par.at("height").is_null() ? std::numeric_limits<double>::infinity() : par.at("height").get<double>();
    io::read_particles_csv((dir / "particles.csv").string(), packing);
    const ContactGraph matrix = io::read_contacts_mtx((dir / "contacts.mtx").string());
    if (matrix.discs() != packing.size())
        throw InputError("validate: contacts.mtx has " + std::to_string(matrix.discs()) + " disc nodes, particles.csv " +
                         std::to_string(packing.size()) + " discs");

    ValidationOptions options;
    options.eps = par.at("eps").get<double>();
    RadiusDistribution radii = RadiusDistribution::mono(1.0);
    bool have_radii = false;
    try {
        radii = make_distribution(distribution_args_from_json(par.at("distribution")));
        have_radii = true;
    } catch (const InputError& e) {
        std::printf("radii: not checked (%s)\n", e.what());
    }
    if (have_radii) options.radii = &radii;

    const ValidationReport report = validate(packing, matrix, options);
    for (const auto& check : report.checks) {
        if (check.failures == 0) {
            if (!a.quiet) std::printf("ok    %s\n", check.name.c_str());
            continue;
        }
        std::printf("FAIL  %s: %zu failures\n", check.name.c_str(), check.failures);
        for (const auto& ex : check.examples) std::printf("      %s\n", ex.c_str());
    }
    const bool ok = report.ok();
    if (!a.quiet || !ok)
        std::printf("%s: %zu discs, %zu contacts: %s\n", a.dir.c_str(), packing.size(), matrix.edges().size(),
                    ok ? "valid" : "INVALID");
    return ok ? 0 : 1;
}

}  // namespace pourpack::cli
