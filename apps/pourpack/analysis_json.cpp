#include "analysis_json.hpp"

#include "text_format.hpp"

#include <cstdio>
#include <string>

namespace pourpack::cli {

namespace {

nlohmann::json histogram_json(const std::map<std::uint32_t, std::size_t>& h) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [f, c] : h) j[std::to_string(f)] = c;
    return j;
}

}  // namespace

nlohmann::json to_json(const CoordinationSummary& s) {
    return {{"count", s.count}, {"mean", s.mean},  {"std", s.std},
            {"min", s.min},     {"max", s.max},    {"histogram", histogram_json(s.histogram)}};
}

nlohmann::json to_json(const DefectReport& d, const LoadedFolder& in) {
    auto id = [&](std::size_t i) -> std::uint64_t { return i < in.ids.size() ? in.ids[i] : i + 1; };
    nlohmann::json j;
    j["source"] = {{"file", in.particles_file}, {"format", in.format}, {"box_from", in.box_source}};
    j["tolerance"] = d.tolerance;
    j["overlapping_pairs"] = d.overlapping_pairs;
    j["worst_overlap"] = d.worst_overlap;
    j["worst_pair"] = d.overlapping_pairs ? nlohmann::json::array({id(d.worst_pair[0]), id(d.worst_pair[1])})
                                          : nlohmann::json(nullptr);
    j["coincident_pairs"] = d.coincident_pairs;
    j["first_coincident_pair"] = d.coincident_pairs
                                     ? nlohmann::json::array({id(d.first_coincident[0]), id(d.first_coincident[1])})
                                     : nlohmann::json(nullptr);
    j["outside"] = d.outside;
    j["worst_outside"] = d.worst_outside;
    j["worst_outside_particle"] = d.outside ? nlohmann::json(id(d.worst_outside_particle)) : nlohmann::json(nullptr);
    j["worst_outside_wall"] = d.outside ? nlohmann::json(d.worst_outside_wall) : nlohmann::json(nullptr);
    j["placement_order"] = false;
    return j;
}

nlohmann::json to_json(const Estimate& e) {
    return {{"mean", e.mean}, {"std", e.std}, {"ci95", e.ci95}, {"count", e.count}};
}

nlohmann::json to_json(const AnalysisResult& a) {
    nlohmann::json j;
    j["n"] = a.n;
    j["dimension"] = a.dimension;
    j["width"] = a.width;
    if (a.dimension == 3) j["depth"] = a.depth;
    j["height"] = a.height;
    if (a.periodic) j["periodic"] = true;
    j["rmin"] = a.rmin;
    j["rmax"] = a.rmax;
    j["polydisperse"] = a.polydisperse;
    j["packing_fraction"] = a.packing_fraction;
    j["packing_fraction_union"] = a.packing_fraction_union;
    j["packing_fraction_interior"] = a.packing_fraction_interior;
    j["zone"] = a.zone;
    j["window"] = {{"x0", a.window[0]}, {"x1", a.window[1]}, {"y0", a.window[2]}, {"y1", a.window[3]}};
    if (a.dimension == 3) {
        j["window"]["z0"] = a.window[4];
        j["window"]["z1"] = a.window[5];
    }
    j["interior_n"] = a.interior_n;
    j["coordination"] = to_json(a.coordination);
    j["coordination_all"] = to_json(a.coordination_all);
    j["wall_contacts"] = nlohmann::json::object();
    for (const Wall w : walls_of(a.dimension))
        j["wall_contacts"][wall_name(w)] = a.wall_contacts[static_cast<std::size_t>(w)];
    nlohmann::json by = nlohmann::json::array();
    for (const RadiusClass& c : a.by_radius)
        by.push_back({{"r_lo", c.r_lo}, {"r_hi", c.r_hi}, {"count", c.count}, {"mean_coordination", c.mean_coordination}});
    j["by_radius"] = by;
    nlohmann::json p;
    p["bin_width"] = a.profiles.empty() ? 0.0 : a.profiles[0].d_hi - a.profiles[0].d_lo;
    for (const char* k : {"d_lo", "d_hi", "packing_fraction", "count", "mean_coordination"}) p[k] = nlohmann::json::array();
    for (const ProfileBin& b : a.profiles) {
        p["d_lo"].push_back(b.d_lo);
        p["d_hi"].push_back(b.d_hi);
        p["packing_fraction"].push_back(b.packing_fraction);
        p["count"].push_back(b.count);
        p["mean_coordination"].push_back(b.mean_coordination);
    }
    j["profiles"] = p;
    return j;
}

nlohmann::json ensemble_json(const Ensemble& e) {
    nlohmann::json j;
    j["runs"] = e.runs().size();
    nlohmann::json m;
    for (const auto& [name, est] : e.metrics()) m[name] = to_json(est);
    j["metrics"] = m;
    j["coordination_histogram"] = histogram_json(e.coordination_histogram());
    nlohmann::json p;
    for (const char* k : {"d_lo", "d_hi"}) p[k] = nlohmann::json::array();
    for (const char* k : {"packing_fraction", "mean_coordination"})
        p[k] = {{"mean", nlohmann::json::array()}, {"ci95", nlohmann::json::array()}, {"runs", nlohmann::json::array()}};
    for (const PooledProfileBin& b : e.profiles()) {
        p["d_lo"].push_back(b.d_lo);
        p["d_hi"].push_back(b.d_hi);
        for (auto [k, est] : {std::pair{"packing_fraction", &b.packing_fraction},
                              std::pair{"mean_coordination", &b.mean_coordination}}) {
            p[k]["mean"].push_back(est->mean);
            p[k]["ci95"].push_back(est->ci95);
            p[k]["runs"].push_back(est->count);
        }
    }
    j["profiles"] = p;
    j["boundary_width_rmax"] = {{"packing_fraction", e.boundary_width_packing_fraction()},
                                {"coordination", e.boundary_width_coordination()}};
    return j;
}

std::string runs_csv(const Ensemble& e) {
    std::string s = "run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union\n";
    for (const RunRecord& r : e.runs()) {
        const AnalysisResult& a = r.analysis;
        s += format("%zu,%llu,%zu,%.17g,%.17g,%.17g,%u,%u,%.17g\n", r.run + 1, static_cast<unsigned long long>(r.seed),
                    a.n, a.packing_fraction, a.packing_fraction_interior, a.coordination.mean, a.coordination.min,
                    a.coordination.max, a.packing_fraction_union);
    }
    return s;
}

std::string analysis_table(const AnalysisResult& a) {
    std::string s;
    const bool spheres = a.dimension == 3;
    const char* const what = spheres ? "spheres" : "discs";
    s += format("%-27s%zu\n", what, a.n);
    if (spheres)
        s += format("packing fraction           %.4f   (4/3 pi sum r^3 / (%g x %g x %g))\n", a.packing_fraction, a.width,
                    a.depth, a.height);
    else
        s += format("packing fraction           %.4f   (pi sum r^2 / (%g x %g))\n", a.packing_fraction, a.width, a.height);
    if (spheres)
        s += format("interior packing fraction  %.4f   (window %.4g..%.4g x %.4g..%.4g x %.4g..%.4g, zone %g Rmax)\n",
                    a.packing_fraction_interior, a.window[0], a.window[1], a.window[2], a.window[3], a.window[4],
                    a.window[5], a.zone);
    else
        s += format("interior packing fraction  %.4f   (window %.4g..%.4g x %.4g..%.4g, zone %g Rmax)\n",
                    a.packing_fraction_interior, a.window[0], a.window[1], a.window[2], a.window[3], a.zone);
    s += format("interior coordination      mean %.3f  std %.3f  range %u..%u  over %zu %s\n", a.coordination.mean,
                a.coordination.std, a.coordination.min, a.coordination.max, a.coordination.count, what);
    s += format(spheres ? "all spheres coordination   mean %.3f  range %u..%u\n"
                        : "all discs coordination     mean %.3f  range %u..%u\n",
                a.coordination_all.mean, a.coordination_all.min,
                a.coordination_all.max);
    s += "interior histogram        ";
    for (const auto& [f, c] : a.coordination.histogram) s += format(" f=%u: %zu", f, c);
    s += "\nwall contacts             ";
    for (const Wall w : walls_of(a.dimension))
        s += format(" %s %zu", wall_name(w), a.wall_contacts[static_cast<std::size_t>(w)]);
    s += "\n";
    for (const RadiusClass& c : a.by_radius)
        s += format("  r in [%.4g, %.4g]: %zu interior %s, mean coordination %.3f\n", c.r_lo, c.r_hi, c.count, what,
                    c.mean_coordination);
    return s;
}

}  // namespace pourpack::cli
