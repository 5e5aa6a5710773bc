#include <cstdio>

#include "commands.hpp"
#include "packing_folder.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/validate.hpp"

namespace pourpack::cli {

void add_validate_options(CLI::App& cmd, ValidateArgs& a) {
    cmd.add_option("dir", a.dir, "output folder of `pourpack generate`")->required();
    cmd.add_flag("--quiet", a.quiet, "print only failures");
}

int run_validate(const ValidateArgs& a) {
    LoadedPacking loaded = load_packing_folder(a.dir);
    if (loaded.summary.is_null()) throw InputError("validate: '" + a.dir + "' has no summary.json");
    if (!loaded.has_matrix) throw InputError("validate: '" + a.dir + "' has no contacts.mtx");
    const Packing& packing = loaded.packing;
    const ContactGraph& matrix = loaded.graph;
    const auto& par = loaded.summary.at("parameters");

    ValidationOptions options;
    options.eps = par.at("eps").get<double>();
    options.neck = par.value("neck", 0.0);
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
