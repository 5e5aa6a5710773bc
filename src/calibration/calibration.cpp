#include "pourpack/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "io/number_text.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack {

namespace {

using detail::shortest_text;
constexpr const char* kFormat = "pourpack-calibration";
constexpr const char* kMetric = "packing_fraction_interior";

// The files data/calibration/*.json, in name order (made by CMake).
struct ShippedFile {
    const char* name;
    const char* text;
};
const ShippedFile kShipped[] = {
#include "shipped_calibrations.inc"
    {nullptr, nullptr}};

}  // namespace

double Calibration::angle_for(double eta) const {
    const auto range = [&] {
        char text[160];
        std::snprintf(text, sizeof text, "interior packing fractions %.4f (rolling angle %g) to %.4f (rolling angle %g)",
                      lowest(), points.back().rolling_angle, highest(), points.front().rolling_angle);
        return "the calibration (" + source + ") reaches " + text;
    };
    if (!(eta <= highest()))
        throw InputError("--target-eta " + shortest_text(eta) + " is denser than the pour: " + range() +
                         "; a denser packing needs compaction (pourpack tap), not friction");
    if (!(eta >= lowest())) throw InputError("--target-eta " + shortest_text(eta) + " is looser than " + range());
    std::size_t i = 0;
    while (i + 2 < points.size() && points[i + 1].mean > eta) ++i;
    const CalibrationPoint &a = points[i], &b = points[i + 1];
    const double f = (a.mean - eta) / (a.mean - b.mean);
    return std::clamp(a.rolling_angle + f * (b.rolling_angle - a.rolling_angle), a.rolling_angle, b.rolling_angle);
}

CalibrationPoint Calibration::at(double angle) const {
    if (angle <= points.front().rolling_angle) return points.front();
    if (angle >= points.back().rolling_angle) return points.back();
    std::size_t i = 0;
    while (points[i + 1].rolling_angle < angle) ++i;
    const CalibrationPoint &a = points[i], &b = points[i + 1];
    const double f = (angle - a.rolling_angle) / (b.rolling_angle - a.rolling_angle);
    return {angle, a.mean + f * (b.mean - a.mean), a.ci95 + f * (b.ci95 - a.ci95)};
}

std::string calibration_key(const DepositionOptions& o, double zone) {
    nlohmann::json k;
    k["dimension"] = o.box.dimension;
    k["width"] = o.box.width;
    if (o.box.dimension == 3) k["depth"] = o.box.depth;
    k["height"] = o.box.has_lid() ? nlohmann::json(o.box.height) : nlohmann::json(nullptr);
    k["periodic"] = o.box.periodic;
    k["radii"] = o.radii.describe();
    k["count"] = o.count;
    k["max_failures"] = o.max_failures;
    k["method"] = o.method == Method::Exact ? "exact" : o.method == Method::Step ? "step" : "rsa";
    k["neck"] = o.neck;
    k["zone"] = zone;
    return k.dump();
}

std::string calibration_json(const Calibration& c) {
    nlohmann::json j;
    j["format"] = kFormat;
    j["metric"] = kMetric;
    j["key"] = nlohmann::json::parse(c.key);
    j["runs"] = c.runs;
    j["seed"] = c.seed;
    j["points"] = nlohmann::json::array();
    for (const CalibrationPoint& p : c.points)
        j["points"].push_back({{"rolling_angle", p.rolling_angle}, {"mean", p.mean}, {"ci95", p.ci95}});
    return j.dump(2) + "\n";
}

Calibration parse_calibration(std::string_view text, const std::string& name) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    const auto fail = [&](const std::string& why) -> InputError { return InputError(name + ": " + why); };
    if (!j.is_object()) throw fail("not a JSON object");
    auto field = [&](const nlohmann::json& o, const char* key) -> const nlohmann::json& {
        const auto it = o.find(key);
        if (it == o.end()) throw fail(std::string("no \"") + key + "\"");
        return *it;
    };
    if (field(j, "format") != kFormat) throw fail("\"format\" is not \"" + std::string(kFormat) + "\"");
    if (field(j, "metric") != kMetric) throw fail("\"metric\" is not \"" + std::string(kMetric) + "\"");
    const nlohmann::json& key = field(j, "key");
    if (!key.is_object()) throw fail("\"key\" is not an object");
    Calibration c;
    c.key = key.dump();
    c.source = name;
    const nlohmann::json& runs = field(j, "runs");
    if (!runs.is_number_unsigned() || runs.get<std::uint64_t>() < 2 || runs.get<std::uint64_t>() > 1000000)
        throw fail("\"runs\" must be a whole number from 2 to 10^6, got " + runs.dump());
    c.runs = runs.get<std::size_t>();
    const nlohmann::json& seed = field(j, "seed");
    if (!seed.is_string()) throw fail("\"seed\" is not a string");
    c.seed = seed.get<std::string>();
    const nlohmann::json& points = field(j, "points");
    if (!points.is_array() || points.size() < 2 || points.size() > 1000)
        throw fail("\"points\" must be an array of 2 to 1000 points");
    for (const nlohmann::json& p : points) {
        if (!p.is_object()) throw fail("a point is not an object");
        CalibrationPoint q;
        double* const fields[] = {&q.rolling_angle, &q.mean, &q.ci95};
        const char* const names[] = {"rolling_angle", "mean", "ci95"};
        for (int k = 0; k < 3; ++k) {
            const nlohmann::json& v = field(p, names[k]);
            if (!v.is_number()) throw fail(std::string("a point's \"") + names[k] + "\" is not a number: " + v.dump());
            *fields[k] = v.get<double>();
        }
        if (!(q.rolling_angle >= 0.0 && q.rolling_angle < 90.0))
            throw fail("rolling_angle must be >= 0 and below 90, got " + shortest_text(q.rolling_angle));
        if (!(q.mean > 0.0 && q.mean < 1.0)) throw fail("mean must be in (0, 1), got " + shortest_text(q.mean));
        if (!(q.ci95 >= 0.0 && q.ci95 < 1.0)) throw fail("ci95 must be in [0, 1), got " + shortest_text(q.ci95));
        if (!c.points.empty()) {
            const CalibrationPoint& last = c.points.back();
            if (!(q.rolling_angle > last.rolling_angle))
                throw fail("the angles must increase, got " + shortest_text(q.rolling_angle) + " after " +
                           shortest_text(last.rolling_angle));
            if (!(q.mean < last.mean))
                throw fail("the mean must fall as the angle grows, got " + shortest_text(q.mean) + " at " +
                           shortest_text(q.rolling_angle) + " after " + shortest_text(last.mean));
        }
        c.points.push_back(q);
    }
    return c;
}

const std::vector<Calibration>& shipped_calibrations() {
    static const std::vector<Calibration> all = [] {
        std::vector<Calibration> out;
        for (std::size_t i = 0; kShipped[i].name; ++i)
            out.push_back(parse_calibration(kShipped[i].text, std::string("shipped ") + kShipped[i].name));
        return out;
    }();
    return all;
}

Calibration calibrate(const GenerateOptions& options, const std::vector<double>& angles, std::int64_t runs,
                      std::int64_t threads, const std::function<void(std::size_t, std::size_t)>& progress) {
    if (!options.rolling_angle.empty() || !options.target_eta.empty())
        throw InputError("calibrate: give the angles with --angles, not --rolling-angle or --target-eta");
    if (angles.size() < 2) throw InputError("calibrate: --angles needs at least two angles");
    for (std::size_t i = 0; i < angles.size(); ++i) {
        if (!(angles[i] >= 0.0 && angles[i] < 90.0))
            throw InputError("calibrate: angles must be >= 0 and below 90, got " + shortest_text(angles[i]));
        if (i && !(angles[i] > angles[i - 1]))
            throw InputError("calibrate: angles must increase, got " + shortest_text(angles[i]) + " after " +
                             shortest_text(angles[i - 1]));
    }
    if (runs < 2) throw InputError("calibrate: --runs must be at least 2, got " + std::to_string(runs));
    const DepositionOptions base = make_deposition_options(options);
    Calibration c;
    c.key = calibration_key(base, boundary_zone(options));
    c.runs = static_cast<std::size_t>(runs);
    c.seed = options.seed;
    c.source = "calibrate";
    // Every angle is checked before the first ensemble runs.
    std::vector<EnsembleOptions> ensembles;
    for (const double a : angles) {
        GenerateOptions g = options;
        g.rolling_angle = shortest_text(a);
        ensembles.push_back(make_ensemble_options(g, runs, threads));
    }
    for (std::size_t k = 0; k < ensembles.size(); ++k) {
        Ensemble e(ensembles[k]);
        e.compute();
        const Estimate& m = e.metrics().at(kMetric);
        c.points.push_back({angles[k], m.mean, m.ci95});
        if (progress) progress(k + 1, ensembles.size());
    }
    for (std::size_t k = 1; k < c.points.size(); ++k)
        if (!(c.points[k].mean < c.points[k - 1].mean))
            throw InputError("calibrate: the interior packing fraction does not fall from rolling angle " +
                             shortest_text(c.points[k - 1].rolling_angle) + " (" + shortest_text(c.points[k - 1].mean) +
                             ") to " + shortest_text(c.points[k].rolling_angle) + " (" +
                             shortest_text(c.points[k].mean) + "): more --runs, or angles further apart");
    return c;
}

TargetChoice choose_rolling_angle(const GenerateOptions& options, const DepositionOptions& deposition) {
    TargetChoice t;
    const double eta = parse_option_number(options.target_eta, "--target-eta");
    if (!(eta > 0.0 && eta < 1.0)) throw InputError("--target-eta must be > 0 and < 1, got " + options.target_eta);
    if (!options.rolling_angle.empty())
        throw InputError("give --target-eta or --rolling-angle, not both (got --rolling-angle " + options.rolling_angle + ")");
    const std::string key = calibration_key(deposition, boundary_zone(options));
    std::vector<Calibration> own;
    if (!options.calibration.empty()) own.push_back(parse_calibration(io::read_text_file(options.calibration), options.calibration));
    const std::vector<Calibration>& pool = options.calibration.empty() ? shipped_calibrations() : own;
    const auto found = std::find_if(pool.begin(), pool.end(), [&](const Calibration& c) { return c.key == key; });
    if (found == pool.end())
        throw InputError("--target-eta: no calibration " +
                         (options.calibration.empty() ? std::string("ships") : "in " + options.calibration) +
                         " for this box and size distribution (" + key +
                         "): make one with `pourpack calibrate` and the same options, then give --calibration FILE");
    t.target = eta;
    t.rolling_angle = found->angle_for(eta);
    t.expected = found->at(t.rolling_angle);
    t.runs = found->runs;
    t.source = found->source;
    return t;
}

}  // namespace pourpack
