#include "cmd_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "options.hpp"
#include "packing_folder.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render.hpp"

namespace fs = std::filesystem;

namespace pourpack::cli {

namespace {

nlohmann::json read_json(const fs::path& path) {
    try {
        return nlohmann::json::parse(io::read_text_file(path.string()));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path.string() + ": " + e.what());
    }
}

/// The requested size distribution from a summary or ensemble "parameters",
/// or null when it cannot be rebuilt (a sieve file that moved, say).
std::unique_ptr<RadiusDistribution> requested_distribution(const nlohmann::json& doc) {
    if (!doc.is_object() || !doc.contains("parameters") || !doc["parameters"].contains("distribution")) return nullptr;
    try {
        return std::make_unique<RadiusDistribution>(
            make_distribution(distribution_args_from_json(doc["parameters"]["distribution"])));
    } catch (const InputError& e) {
        std::fprintf(stderr, "pourpack: plot: the requested distribution is not drawn (%s)\n", e.what());
        return nullptr;
    } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "pourpack: plot: the requested distribution is not drawn (%s)\n", e.what());
        return nullptr;
    }
}

std::string description_of(const nlohmann::json& doc) {
    if (doc.is_object() && doc.contains("parameters") && doc["parameters"].contains("distribution_description") &&
        doc["parameters"]["distribution_description"].is_string())
        return doc["parameters"]["distribution_description"].get<std::string>();
    return "";
}

/// The radii of a packing folder, or pooled over the run-* folders of an
/// ensemble kept with --keep.
render::Figure radius_plot(const fs::path& dir, bool ensemble, const nlohmann::json& ensemble_doc, int bins) {
    if (!ensemble) {
        const LoadedPacking in = load_packing_folder(dir.string());
        const auto requested = requested_distribution(in.summary);
        return render::radius_figure(in.packing.r, requested.get(), description_of(in.summary), bins);
    }
    std::vector<fs::path> runs;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_directory() && entry.path().filename().string().rfind("run-", 0) == 0 &&
            fs::exists(entry.path() / "particles.csv"))
            runs.push_back(entry.path());
    if (runs.empty())
        throw InputError("plot --what radius: the ensemble '" + dir.string() +
                         "' kept no runs (run `pourpack ensemble ... --keep`)");
    std::sort(runs.begin(), runs.end());
    std::vector<double> radii;
    for (const fs::path& run : runs) {
        Packing p;
        io::read_particles_csv((run / "particles.csv").string(), p);
        radii.insert(radii.end(), p.r.begin(), p.r.end());
    }
    const auto requested = requested_distribution(ensemble_doc);
    return render::radius_figure(radii, requested.get(), description_of(ensemble_doc), bins, runs.size());
}

}  // namespace

void add_plot_options(CLI::App& cmd, PlotArgs& a) {
    cmd.add_option("dir", a.dir, "a packing folder (with analysis.json) or an ensemble folder (ensemble.json)")
        ->required();
    cmd.add_option("--what", a.what, "coordination|profile|radius (default coordination)");
    cmd.add_option("--out", a.out, "FILE.png|.svg|.pdf")->required();
    cmd.add_option("--width-px", a.width_px, "plot width in pixels (default 900; the height follows)");
    cmd.add_option("--bins", a.bins, "bins of the radius histogram (default: sqrt(n), 5..30)");
    cmd.add_flag("--quiet", a.quiet, "print nothing on success");
}

int run_plot(const PlotArgs& a) {
    const render::PlotKind kind = render::parse_plot_kind(a.what);
    render::image_format(a.out);
    const std::uint64_t width = parse_unsigned(a.width_px, "--width-px");
    if (width < 200 || width > 32767) throw InputError("--width-px: '" + a.width_px + "' is not in 200..32767");
    int bins = 0;
    if (!a.bins.empty()) {
        const std::uint64_t b = parse_unsigned(a.bins, "--bins");
        if (b < 1 || b > 1000) throw InputError("--bins: '" + a.bins + "' is not in 1..1000");
        bins = static_cast<int>(b);
    }
    const fs::path dir(a.dir);
    if (!fs::is_directory(dir)) throw InputError("plot: '" + a.dir + "' is not a folder");
    const bool ensemble = fs::exists(dir / "ensemble.json");
    nlohmann::json doc;
    if (ensemble) {
        doc = read_json(dir / "ensemble.json");
        // The boundary zone guide needs Rmax, which ensemble.json leaves out.
        if (kind == render::PlotKind::Profile && doc.contains("parameters") && !doc["parameters"].contains("rmax"))
            if (const auto d = requested_distribution(doc)) doc["parameters"]["rmax"] = d->rmax();
    } else if (kind != render::PlotKind::Radius) {
        if (!fs::exists(dir / "analysis.json"))
            throw InputError("plot: '" + a.dir + "' has no analysis.json: run `pourpack analyze " + a.dir + "` first");
        doc = read_json(dir / "analysis.json");
    }
    render::Figure figure;
    switch (kind) {
        case render::PlotKind::Coordination: figure = render::coordination_figure(doc); break;
        case render::PlotKind::Profile: figure = render::profile_figure(doc); break;
        case render::PlotKind::Radius: figure = radius_plot(dir, ensemble, doc, bins); break;
    }
    const fs::path out(a.out);
    if (out.has_parent_path() && !fs::exists(out.parent_path())) {
        std::error_code ec;
        fs::create_directories(out.parent_path(), ec);
        if (ec) throw InputError("--out: cannot create '" + out.parent_path().string() + "': " + ec.message());
    }
    render::write_figure(figure, a.out, static_cast<int>(width));
    if (!a.quiet) std::printf("%s: %s plot of %s\n", a.out.c_str(), a.what.c_str(), a.dir.c_str());
    return 0;
}

}  // namespace pourpack::cli
