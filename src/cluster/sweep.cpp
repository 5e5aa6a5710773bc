#include "pourpack/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "pourpack/error.hpp"
#include "pourpack/shards.hpp"

using nlohmann::json;

namespace pourpack {

const std::vector<std::string>& sweep_parameter_names() {
    static const std::vector<std::string> names{"dim",    "width",           "depth",  "height",    "radius",
                                                "mixture", "by",             "normal", "lognormal", "sieve",
                                                "eps",    "max-failures",    "count",  "method",    "target-fraction",
                                                "dy",     "neck",            "rolling-angle", "zone"};
    return names;
}

namespace {

std::int64_t whole(const std::string& name, const std::string& value) {
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc() || ptr != value.data() + value.size())
        throw InputError("--param " + name + "=" + value + ": '" + value + "' is not a whole number");
    return v;
}

void set_option(GenerateOptions& g, const std::string& name, const std::string& value) {
    if (name == "dim") g.dim = whole(name, value);
    else if (name == "width") g.width = value;
    else if (name == "depth") g.depth = value;
    else if (name == "height") g.height = value;
    else if (name == "radius") g.radii.radius = value;
    else if (name == "mixture") g.radii.mixture = value;
    else if (name == "by") g.radii.by = value;
    else if (name == "normal") g.radii.normal = value;
    else if (name == "lognormal") g.radii.lognormal = value;
    else if (name == "sieve") g.radii.sieve = value;
    else if (name == "eps") g.eps = value;
    else if (name == "max-failures") g.max_failures = whole(name, value);
    else if (name == "count") g.count = whole(name, value);
    else if (name == "method") g.method = value;
    else if (name == "target-fraction") g.target_fraction = value;
    else if (name == "dy") g.dy = value;
    else if (name == "neck") g.neck = value;
    else if (name == "rolling-angle") g.rolling_angle = value;
    else if (name == "zone") g.zone_text = value;
    else throw InputError("--param: unknown parameter '" + name + "'");
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (const char c : s) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

}  // namespace

std::vector<SweepParameter> parse_sweep_parameters(const std::vector<std::string>& texts) {
    std::vector<SweepParameter> out;
    std::vector<std::string> unknown;
    const auto& names = sweep_parameter_names();
    for (const std::string& t : texts) {
        const std::size_t eq = t.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--param: '" + t + "' is not NAME=VALUE (e.g. radius=3:7)");
        const std::string name = t.substr(0, eq), value = t.substr(eq + 1);
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            if (std::find(unknown.begin(), unknown.end(), name) == unknown.end()) unknown.push_back(name);
            continue;
        }
        if (value.empty()) throw InputError("--param: '" + t + "' has an empty value");
        auto it = std::find_if(out.begin(), out.end(), [&](const SweepParameter& p) { return p.name == name; });
        if (it == out.end()) it = out.insert(out.end(), SweepParameter{name, {}});
        if (std::find(it->values.begin(), it->values.end(), value) != it->values.end())
            throw InputError("--param: '" + t + "' is given twice");
        it->values.push_back(value);
    }
    if (!unknown.empty()) {
        std::string list;
        for (const auto& u : unknown) list += (list.empty() ? "'" : ", '") + u + "'";
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw InputError("--param: unknown parameter" + std::string(unknown.size() > 1 ? "s " : " ") + list +
                         " (known: " + known + ")");
    }
    if (out.empty()) throw InputError("--param: give at least one NAME=VALUE");
    return out;
}

std::vector<SweepPoint> sweep_grid(const GenerateOptions& base, const std::vector<SweepParameter>& parameters) {
    std::size_t total = 1;
    for (const auto& p : parameters) {
        total *= p.values.size();
        if (total > 100000) throw InputError("--param: the grid has more than 100000 points");
    }
    std::vector<SweepPoint> points;
    for (std::size_t i = 0; i < total; ++i) {
        SweepPoint pt;
        pt.generate = base;
        std::size_t rest = i;
        std::vector<std::size_t> digit(parameters.size());
        for (std::size_t k = parameters.size(); k-- > 0;) {
            digit[k] = rest % parameters[k].values.size();
            rest /= parameters[k].values.size();
        }
        std::string label;
        for (std::size_t k = 0; k < parameters.size(); ++k) {
            const std::string& v = parameters[k].values[digit[k]];
            pt.values.push_back(v);
            set_option(pt.generate, parameters[k].name, v);
            label += (label.empty() ? "" : " ") + parameters[k].name + "=" + v;
        }
        try {
            make_deposition_options(pt.generate);
            contact_eps(pt.generate, make_distribution(pt.generate.radii));
            boundary_zone(pt.generate);
        } catch (const InputError& e) {
            throw InputError("sweep point " + label + ": " + e.what());
        }
        points.push_back(std::move(pt));
    }
    return points;
}

std::string sweep_key_json(const GenerateOptions& base, const std::vector<SweepParameter>& parameters, std::size_t runs) {
    json j;
    j["generate"] = json::parse(generate_key_json(base));
    json p = json::array();
    for (const auto& q : parameters) p.push_back({{"name", q.name}, {"values", q.values}});
    j["parameters"] = p;
    j["runs"] = runs;
    return j.dump();
}

void sweep_from_key(const std::string& key, const std::string& file, GenerateOptions& base,
                    std::vector<SweepParameter>& parameters, std::size_t& runs) {
    const json j = json::parse(key, nullptr, false);
    const auto bad = [&](const char* what) { return InputError(file + ": the sweep's \"key\" " + what); };
    if (!j.is_object() || j.size() != 3 || !j.contains("generate") || !j.contains("parameters") || !j.contains("runs"))
        throw bad("is not {generate, parameters, runs}");
    base = generate_options_from_key(j["generate"].dump(), file);
    if (!j["runs"].is_number_unsigned() || j["runs"].get<std::uint64_t>() < 1) throw bad("has no runs >= 1");
    runs = j["runs"].get<std::size_t>();
    if (!j["parameters"].is_array()) throw bad("has no parameter list");
    std::vector<std::string> texts;
    for (const json& q : j["parameters"]) {
        if (!q.is_object() || !q.contains("name") || !q["name"].is_string() || !q.contains("values") ||
            !q["values"].is_array())
            throw bad("has a malformed parameter");
        for (const json& v : q["values"]) {
            if (!v.is_string()) throw bad("has a value that is not a string");
            texts.push_back(q["name"].get<std::string>() + "=" + v.get<std::string>());
        }
    }
    parameters = parse_sweep_parameters(texts);
}

std::string sweep_csv(const std::vector<SweepParameter>& parameters, const std::vector<SweepPoint>& points,
                      const std::vector<EnsembleResult>& results) {
    std::string s;
    for (const auto& p : parameters) s += csv_field(p.name) + ",";
    s += "runs";
    for (const auto& m : ensemble_metric_names()) s += "," + m + "_mean," + m + "_ci95";
    s += "\n";
    char buf[64];
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (const auto& v : points[i].values) s += csv_field(v) + ",";
        s += std::to_string(results[i].runs);
        for (const auto& m : ensemble_metric_names()) {
            const Estimate& e = results[i].metrics.at(m);
            std::snprintf(buf, sizeof buf, ",%.17g", e.mean);
            s += buf;
            std::snprintf(buf, sizeof buf, ",%.17g", e.ci95);
            s += buf;
        }
        s += "\n";
    }
    return s;
}

}  // namespace pourpack
