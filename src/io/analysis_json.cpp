#include "pourpack/analysis_json.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "pourpack/container.hpp"
#include "pourpack/wall.hpp"

namespace pourpack {

namespace {

nlohmann::json histogram_json(const std::map<std::uint32_t, std::size_t>& h) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [f, c] : h) j[std::to_string(f)] = c;
    return j;
}

nlohmann::json coordination_json(const CoordinationSummary& s) {
    return {{"count", s.count}, {"mean", s.mean},  {"std", s.std},
            {"min", s.min},     {"max", s.max},    {"histogram", histogram_json(s.histogram)}};
}

nlohmann::json estimate_json(const Estimate& e) {
    return {{"mean", e.mean}, {"std", e.std}, {"ci95", e.ci95}, {"count", e.count}};
}

}  // namespace

Container container_of(const AnalysisResult& a) {
    Container box;
    box.dimension = a.dimension;
    box.width = a.width;
    box.depth = a.depth;
    box.height = a.height;
    box.periodic = a.periodic;
    box.cylinder = a.cylinder;
    box.cyl_radius = a.cyl_radius;
    return box;
}

std::string defects_json(const DefectReport& d, const LoadedFolder& in) {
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
    return j.dump();
}

std::string analysis_json(const AnalysisResult& a) {
    nlohmann::json j;
    j["n"] = a.n;
    j["dimension"] = a.dimension;
    j["width"] = a.width;
    if (a.dimension == 3) j["depth"] = a.depth;
    j["height"] = a.height;
    if (a.periodic) j["periodic"] = true;
    if (a.cylinder) {
        j["container"] = "cylinder";
        j["cyl_radius"] = a.cyl_radius;
    }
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
    if (a.cylinder) {
        // The window is the coaxial cylinder (x0..y1: its bounding square).
        j["window"]["shape"] = "cylinder";
        j["window"]["radius"] = a.window_radius;
        j["window"]["axis_x"] = a.cyl_radius;
        j["window"]["axis_y"] = a.cyl_radius;
    }
    j["interior_n"] = a.interior_n;
    j["coordination"] = coordination_json(a.coordination);
    j["coordination_all"] = coordination_json(a.coordination_all);
    j["wall_contacts"] = nlohmann::json::object();
    const Container box = container_of(a);
    for (const Wall w : walls_of(a.dimension))
        if (!a.cylinder || box.has_wall(w)) j["wall_contacts"][box.name_of(w)] = a.wall_contacts[static_cast<std::size_t>(w)];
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
    if (a.cylinder) {
        nlohmann::json q;
        q["bin_width"] = a.radial_profile.empty() ? 0.0 : a.radial_profile[0].d_hi - a.radial_profile[0].d_lo;
        for (const char* k : {"distance", "packing_fraction", "mean_coordination", "count"}) q[k] = nlohmann::json::array();
        for (const ProfileBin& b : a.radial_profile) {
            q["distance"].push_back(b.d_lo);
            q["packing_fraction"].push_back(b.packing_fraction);
            q["mean_coordination"].push_back(b.mean_coordination);
            q["count"].push_back(b.count);
        }
        j["radial_profile"] = q;
    }
    // psi6 of discs, Steinhardt Q6 of spheres: the interior mean (null: NaN).
    j[a.dimension == 3 ? "q6_mean" : "psi6_mean"] = a.bond_order_mean;
    return j.dump();
}

std::string ensemble_results_json(const Ensemble& e) {
    nlohmann::json j;
    j["runs"] = e.runs().size();
    nlohmann::json m;
    for (const auto& [name, est] : e.metrics()) m[name] = estimate_json(est);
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
    return j.dump();
}

}  // namespace pourpack
