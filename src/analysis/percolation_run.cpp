#include <nlohmann/json.hpp>
#include <string>

#include "pourpack/percolation_run.hpp"
#include "pourpack/wall.hpp"

namespace pourpack {

PercolationRun run_percolation(const ContactGraph& input, const Packing* packing, double rmax,
                               const PercolateSettings& s, const PercolationJob& job) {
    PercolationRun run(s.percolation);
    run.discs = input.discs();
    run.dimension = input.dimension();
    run.condition = s.conducting;
    ContactGraph graph = input;
    if (!(rmax > 0.0) && packing) rmax = packing->max_radius();
    if (s.top_zone > 0.0) {
        const std::vector<bool> top = top_zone(*packing, s.top_zone, rmax);
        for (bool b : top) run.zone_discs += b;
        graph = with_lid_contacts(graph, top);
        run.top_zone = s.top_zone;
        run.rmax = rmax;
        run.top = packing->top();
    }
    // The positions of the percolated discs (and the periodic axes).
    std::optional<Packing> kept;
    if (s.conducting) {
        std::vector<bool> mask(graph.discs());
        for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = (*s.conducting)(packing->r[i]);
        run.conduction = conduction(graph, mask, NetworkGeometry::of(*packing));
        graph = induced_subgraph(graph, mask);
        kept = induced_packing(*packing, mask);
    }
    NetworkGeometry geometry;
    geometry.dimension = run.dimension;
    if (kept) geometry = NetworkGeometry::of(*kept);
    else if (packing) geometry = NetworkGeometry::of(*packing);
    run.periodic = geometry.periodic();
    run.edges = graph.edges().size();
    run.percolation.compute(graph, geometry, job);
    return run;
}

namespace {

nlohmann::json threshold_json(const ThresholdEstimate& t) {
    return {{"mean", t.mean}, {"ci95", t.ci95}, {"sd", t.sd},         {"min", t.min},
            {"max", t.max},   {"runs", t.runs}, {"defined", t.defined}};
}

nlohmann::json fit_json(const PowerLawFit& f, const char* method, const char* scale, const char* value) {
    return {{"method", method},         {"dimension", f.exponent},   {"error", f.error},
            {"runs_mean", f.runs_mean}, {"runs_ci95", f.runs_ci95}, {"runs_fitted", f.runs_fitted},
            {scale, f.scale},           {value, f.value}};
}

}  // namespace

std::string percolation_json(const PercolationRun& run) {
    const Percolation& perc = run.percolation;
    const PercolationOptions& options = perc.options();
    const int dim = run.dimension;
    nlohmann::json j;
    j["mode"] = mode_name(options.mode);
    j["runs"] = options.runs;
    j["seed"] = options.seed;
    j["points"] = options.points;
    j["discs"] = run.discs;
    // 2D packings with walls keep their form; 3D and periodic ones say so.
    if (dim != 2 || run.periodic) {
        j["dimension"] = dim;
        j["periodic"] = run.periodic;
        nlohmann::json how = nlohmann::json::object();
        for (SpanDirection d : options.directions) {
            if (perc.wraps(d)) {
                how[direction_name(d)] = std::string("wraps around ") + "xyz"[direction_axis(d, dim)];
            } else {
                const auto w = direction_walls(d);
                how[direction_name(d)] = std::string(wall_name(w[0])) + " to " + wall_name(w[1]);
            }
        }
        j["spanning"] = how;
    }
    j["network"] = {{"discs", perc.discs()}, {"edges", run.edges}, {"elements", perc.elements()}};
    j["top_zone"] = run.top_zone > 0.0
                        ? nlohmann::json{{"zone", run.top_zone}, {"rmax", run.rmax}, {"top", run.top}, {"discs", run.zone_discs}}
                        : nlohmann::json(nullptr);
    j["curve"] =
        "canonical: run-averaged microcanonical observables convolved with binomial weights (Newman-Ziff)";
    j["directions"] = nlohmann::json::array();
    for (SpanDirection d : options.directions) j["directions"].push_back(direction_name(d));
    j["threshold"] = threshold_json(perc.threshold());
    j["thresholds"] = nlohmann::json::object();
    for (SpanDirection d : options.directions) j["thresholds"][direction_name(d)] = threshold_json(perc.threshold(d));
    if (run.conduction) {
        const Conduction& cond = *run.conduction;
        nlohmann::json c = {{"condition", run.condition->text()},
                            {"discs", cond.discs},
                            {"conducting", cond.conducting},
                            {"fraction", cond.fraction},
                            {"clusters", cond.clusters},
                            {"largest_cluster", cond.largest_cluster}};
        for (SpanDirection d : options.directions) {
            const auto k = static_cast<std::size_t>(d);
            c[direction_name(d)] = {
                {"spans", cond.spans[k]},
                {"spanning_cluster", cond.spanning_cluster[k]},
                {"spanning_fraction", cond.conducting > 0 ? static_cast<double>(cond.spanning_cluster[k]) /
                                                                 static_cast<double>(cond.conducting)
                                                           : 0.0}};
        }
        j["conducting"] = c;
    } else {
        j["conducting"] = nullptr;
    }
    const ClusterSizeDistribution& ns = perc.cluster_sizes();
    j["cluster_sizes"] = ns.defined ? nlohmann::json{{"p", ns.p},
                                                     {"occupied", ns.occupied},
                                                     {"mean_largest", ns.mean_largest},
                                                     {"mean_clusters", ns.mean_clusters},
                                                     {"size", ns.size},
                                                     {"count", ns.count},
                                                     {"n_s", ns.n_s}}
                                    : nlohmann::json(nullptr);
    const FractalDimension& fd = perc.fractal();
    j["fractal"] = fd.defined
                       ? nlohmann::json{{"p", fd.p},
                                        {"occupied", fd.occupied},
                                        {"spacing", fd.spacing},
                                        {"mean_mass", fd.mean_mass},
                                        {"fit", {{"min_spacings", options.fit_min}, {"max_extent", options.fit_max}}},
                                        {"mass_radius", fit_json(fd.mass_radius, "sandbox", "r", "M")},
                                        {"mass_radius_centre", fit_json(fd.mass_radius_centre, "centre of mass", "r", "M")},
                                        {"box_counting", fit_json(fd.box_counting, "box counting", "box", "N")}}
                       : nlohmann::json(nullptr);
    return j.dump();
}

}  // namespace pourpack
