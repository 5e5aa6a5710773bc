#include "pourpack/shards.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/output_folder.hpp"
#include "pourpack/packing_writer.hpp"
#include "pourpack/version.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace pourpack {

namespace {

// A text from a file, quoted and escaped for a one-line message.
std::string quoted_text(const std::string& s) { return json(s).dump(); }

json number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

// The 1-based line of byte offset `byte` of `text`.
std::size_t line_of(std::string_view text, std::size_t byte) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < std::min(byte, text.size()); ++i)
        if (text[i] == '\n') ++line;
    return line;
}

// A JSON object's fields, read strictly: every key asked for must be there
// with its type, and no key may be left unread (checked by done()).
class Fields {
public:
    Fields(const json& j, std::string where) : j_(j), where_(std::move(where)) {
        if (!j.is_object()) fail("not a JSON object");
    }
    [[noreturn]] void fail(const std::string& why) const { throw InputError(where_ + ": " + why); }
    const json& at(const char* key) {
        const auto it = j_.find(key);
        if (it == j_.end()) fail(std::string("missing \"") + key + "\"");
        used_.insert(key);
        return *it;
    }
    std::uint64_t unsigned_int(const char* key) {
        const json& v = at(key);
        if (!v.is_number_unsigned()) fail(std::string("\"") + key + "\" is not a whole number >= 0");
        return v.get<std::uint64_t>();
    }
    std::size_t size(const char* key) {
        const std::uint64_t v = unsigned_int(key);
        if (v > std::numeric_limits<std::uint32_t>::max() * std::uint64_t{1024})
            fail(std::string("\"") + key + "\" is too large");
        return static_cast<std::size_t>(v);
    }
    std::int64_t integer(const char* key) {
        const json& v = at(key);
        if (!v.is_number_integer()) fail(std::string("\"") + key + "\" is not an integer");
        return v.get<std::int64_t>();
    }
    std::string string(const char* key) {
        const json& v = at(key);
        if (!v.is_string()) fail(std::string("\"") + key + "\" is not a string");
        return v.get<std::string>();
    }
    bool boolean(const char* key) {
        const json& v = at(key);
        if (!v.is_boolean()) fail(std::string("\"") + key + "\" is not true or false");
        return v.get<bool>();
    }
    double real(const json& v, const std::string& what) const {
        if (v.is_number()) return v.get<double>();
        if (v.is_string()) {
            const std::string s = v.get<std::string>();
            if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
            if (s == "inf") return std::numeric_limits<double>::infinity();
            if (s == "-inf") return -std::numeric_limits<double>::infinity();
        }
        fail("\"" + what + "\" is not a number");
    }
    double real(const char* key) { return real(at(key), key); }
    void done() const {
        for (const auto& [k, v] : j_.items())
            if (!used_.count(k)) fail("unexpected key " + quoted_text(k));
    }

private:
    const json& j_;
    std::string where_;
    std::set<std::string> used_;
};

std::uint32_t small_count(const json& v, Fields& f, const char* what) {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
        f.fail(std::string("\"") + what + "\" entry is not a whole number 0..2^32-1");
    return static_cast<std::uint32_t>(v.get<std::uint64_t>());
}

json parse_json(std::string_view text, const std::string& file) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(file + ":" + std::to_string(line_of(text, e.byte > 0 ? e.byte - 1 : 0)) +
                         ": malformed JSON");
    } catch (const json::exception& e) {
        // A number out of range ("number overflow parsing '1e999'"): the line of that number.
        const std::string what = e.what();
        const std::size_t q = what.find('\''), q2 = what.rfind('\'');
        const std::size_t at = q != std::string::npos && q2 > q ? text.find(what.substr(q + 1, q2 - q - 1)) : 0;
        throw InputError(file + ":" + std::to_string(line_of(text, at == std::string_view::npos ? 0 : at)) +
                         ": a number out of range");
    }
}

}  // namespace

Shard parse_shard(std::string_view text, std::string_view option) {
    const std::size_t slash = text.find('/');
    Shard s;
    const auto bad = [&](const std::string& why) {
        return InputError(std::string(option) + ": '" + std::string(text) + "' " + why);
    };
    std::uint64_t index = 0, count = 0;
    if (slash == std::string_view::npos || !io::detail::parse_uint(text.substr(0, slash), index) ||
        !io::detail::parse_uint(text.substr(slash + 1), count))
        throw bad("is not I/K (shard I of K, whole numbers, e.g. 2/8)");
    s.index = static_cast<std::size_t>(index);
    s.count = static_cast<std::size_t>(count);
    if (s.count < 1) throw bad("has K = 0: K must be >= 1");
    if (s.index < 1 || s.index > s.count) throw bad("has I out of 1..K");
    if (s.count > (std::size_t{1} << 24)) throw bad("has K > 2^24");
    return s;
}

std::string shard_text(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

namespace {

// Shard s's block [first, last) of `tasks`: floor(i * tasks / K) without
// overflow, as tasks = q K + r gives i q + floor(i r / K), with i r < K^2 <= 2^48.
std::pair<std::size_t, std::size_t> shard_block(std::size_t tasks, const Shard& s) {
    const std::size_t q = tasks / s.count, r = tasks % s.count;
    const auto bound = [&](std::size_t i) { return i * q + i * r / s.count; };
    return {bound(s.index - 1), bound(s.index)};
}

}  // namespace

std::vector<std::size_t> shard_tasks(std::size_t tasks, const Shard& s) {
    const auto [first, last] = shard_block(tasks, s);
    std::vector<std::size_t> out;
    out.reserve(last - first);
    for (std::size_t t = first; t < last; ++t) out.push_back(t);
    return out;
}

std::vector<RunRecord> compute_tasks(const std::vector<EnsembleOptions>& points, const std::vector<std::size_t>& indices,
                                     const std::function<void(std::size_t, const RunRecord&)>& done) {
    if (points.empty()) throw std::invalid_argument("compute_tasks: no points");
    const std::size_t runs = points[0].runs;
    std::vector<RunRecord> out(indices.size());
    // Point by point, in the order of the tasks (a shard's block is contiguous).
    for (std::size_t i = 0; i < indices.size();) {
        const std::size_t point = indices[i] / runs;
        if (point >= points.size() || points[point].runs != runs)
            throw std::invalid_argument("compute_tasks: task " + std::to_string(indices[i]) + " out of range");
        std::vector<std::size_t> mine;
        std::size_t j = i;
        for (; j < indices.size() && indices[j] / runs == point; ++j) mine.push_back(indices[j] % runs);
        EnsembleOptions o = points[point];
        if (done) {
            auto keep = o.on_run;
            o.on_run = [&, keep, point](std::size_t run, std::uint64_t seed, const Deposition& d, const ContactGraph& g,
                                        const AnalysisResult& a) {
                if (keep) keep(run, seed, d, g, a);
                done(point * runs + run, RunRecord{run, seed, d.stats().attempts, a});
            };
        }
        std::vector<RunRecord> records = compute_runs(o, mine);
        for (std::size_t k = 0; k < records.size(); ++k) out[i + k] = std::move(records[k]);
        i = j;
    }
    return out;
}

std::string generate_key_json(const GenerateOptions& a) {
    json j;
    j["dim"] = a.dim;
    j["width"] = a.width;
    j["depth"] = a.depth;
    j["height"] = a.height;
    j["periodic"] = a.periodic;
    j["distribution"] = json::parse(distribution_json(a.radii));
    j["seed"] = a.seed;
    j["eps"] = a.eps;
    j["max_failures"] = a.max_failures;
    j["count"] = a.count;
    j["method"] = a.method;
    j["target_fraction"] = a.target_fraction;
    j["dy"] = a.dy;
    j["neck"] = a.neck;
    // Only when given, so shard folders of runs without it keep their key.
    if (!a.rolling_angle.empty()) j["rolling_angle"] = a.rolling_angle;
    if (!a.target_eta.empty()) j["target_eta"] = a.target_eta;
    if (!a.calibration.empty()) j["calibration"] = a.calibration;
    if (a.container != "box") j["container"] = a.container, j["cyl_radius"] = a.cyl_radius;
    j["zone"] = a.zone_text;
    return j.dump();
}

GenerateOptions generate_options_from_key(std::string_view text, const std::string& file) {
    const json j = parse_json(text, file);
    Fields f(j, file);
    GenerateOptions a;
    a.dim = f.integer("dim");
    a.width = f.string("width");
    a.depth = f.string("depth");
    a.height = f.string("height");
    a.periodic = f.boolean("periodic");
    {
        const json& d = f.at("distribution");
        Fields g(d, file + ": \"distribution\"");
        a.radii.radius = g.string("radius");
        a.radii.mixture = g.string("mixture");
        a.radii.by = g.string("by");
        a.radii.normal = g.string("normal");
        a.radii.lognormal = g.string("lognormal");
        a.radii.sieve = g.string("sieve");
        g.done();
        // distribution_json writes "7" for "no option"; both give the same distribution.
    }
    a.seed = f.string("seed");
    a.eps = f.string("eps");
    a.max_failures = f.integer("max_failures");
    a.count = f.integer("count");
    a.method = f.string("method");
    a.target_fraction = f.string("target_fraction");
    a.dy = f.string("dy");
    a.neck = f.string("neck");
    if (j.contains("rolling_angle")) a.rolling_angle = f.string("rolling_angle");
    if (j.contains("target_eta")) a.target_eta = f.string("target_eta");
    if (j.contains("calibration")) a.calibration = f.string("calibration");
    if (j.contains("container")) a.container = f.string("container"), a.cyl_radius = f.string("cyl_radius");
    a.zone_text = f.string("zone");
    f.done();
    return a;
}

std::string run_record_line(const RunRecord& r) {
    const AnalysisResult& a = r.analysis;
    json j;
    j["run"] = r.run;
    j["seed"] = r.seed;
    j["attempts"] = r.attempts;
    j["n"] = a.n;
    j["packing_fraction"] = number(a.packing_fraction);
    j["packing_fraction_interior"] = number(a.packing_fraction_interior);
    j["packing_fraction_union"] = number(a.packing_fraction_union);
    json h = json::array();
    for (const auto& [f, c] : a.coordination.histogram) h.push_back({f, c});
    j["coordination"] = {{"count", a.coordination.count},
                         {"mean", number(a.coordination.mean)},
                         {"min", a.coordination.min},
                         {"max", a.coordination.max},
                         {"histogram", h}};
    json p = json::array();
    for (const ProfileBin& b : a.profiles)
        p.push_back({number(b.d_lo), number(b.d_hi), number(b.packing_fraction), b.count, number(b.mean_coordination)});
    j["profiles"] = p;
    return j.dump();
}

RunRecord parse_run_record(std::string_view text, const std::string& file, std::size_t line) {
    const std::string where = file + ":" + std::to_string(line);
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception&) {  // malformed, or a number out of range
        throw InputError(where + ": malformed record (not one JSON object of finite numbers)");
    }
    Fields f(j, where);
    RunRecord r{};
    r.run = f.size("run");
    r.seed = f.unsigned_int("seed");
    r.attempts = f.unsigned_int("attempts");
    AnalysisResult& a = r.analysis;
    a.n = f.size("n");
    a.packing_fraction = f.real("packing_fraction");
    a.packing_fraction_interior = f.real("packing_fraction_interior");
    a.packing_fraction_union = f.real("packing_fraction_union");
    {
        Fields c(f.at("coordination"), where + ": \"coordination\"");
        a.coordination.count = c.size("count");
        a.coordination.mean = c.real("mean");
        const json& mn = c.at("min");
        const json& mx = c.at("max");
        a.coordination.min = small_count(mn, c, "min");
        a.coordination.max = small_count(mx, c, "max");
        const json& h = c.at("histogram");
        if (!h.is_array()) c.fail("\"histogram\" is not an array");
        for (const json& e : h) {
            if (!e.is_array() || e.size() != 2) c.fail("\"histogram\" entry is not [f, count]");
            const std::uint32_t k = small_count(e[0], c, "histogram");
            if (!e[1].is_number_unsigned()) c.fail("\"histogram\" count is not a whole number");
            if (!a.coordination.histogram.emplace(k, e[1].get<std::size_t>()).second)
                c.fail("\"histogram\" repeats f = " + std::to_string(k));
        }
        c.done();
    }
    const json& p = f.at("profiles");
    if (!p.is_array()) f.fail("\"profiles\" is not an array");
    for (const json& e : p) {
        if (!e.is_array() || e.size() != 5) f.fail("\"profiles\" entry is not [d_lo, d_hi, eta, count, f]");
        if (!e[3].is_number_unsigned()) f.fail("\"profiles\" count is not a whole number");
        a.profiles.push_back({f.real(e[0], "d_lo"), f.real(e[1], "d_hi"), f.real(e[2], "packing_fraction"),
                              e[3].get<std::size_t>(), f.real(e[4], "mean_coordination")});
    }
    f.done();
    return r;
}

std::string shard_manifest_json(const ShardManifest& m) {
    json j;
    j["format"] = "pourpack-shard";
    j["version"] = m.version;
    j["study"] = m.study;
    j["key"] = json::parse(m.key);
    j["shard"] = m.shard.index;
    j["shards"] = m.shard.count;
    j["tasks"] = m.tasks;
    json t = json::array();
    for (const std::size_t i : m.indices) t.push_back(i + 1);
    j["shard_tasks"] = t;
    return j.dump(2) + "\n";
}

ShardManifest read_shard_manifest(const std::string& path) {
    const std::string text = io::read_text_file(path);
    const json j = parse_json(text, path);
    // Errors name the line of the key when the file is shard_manifest_json's layout.
    const auto where = [&](const char* key) {
        const std::size_t at = text.find(std::string("\"") + key + "\"");
        return path + ":" + std::to_string(at == std::string::npos ? 1 : line_of(text, at));
    };
    if (!j.is_object()) throw InputError(path + ":1: not a JSON object");
    for (const char* key : {"format", "version", "study", "key", "shard", "shards", "tasks", "shard_tasks"})
        if (!j.contains(key)) throw InputError(path + ":1: missing \"" + key + "\"");
    for (const auto& [k, v] : j.items())
        if (!(k == "format" || k == "version" || k == "study" || k == "key" || k == "shard" || k == "shards" ||
              k == "tasks" || k == "shard_tasks"))
            throw InputError(where(k.c_str()) + ": unexpected key " + quoted_text(k));
    if (j["format"] != "pourpack-shard") throw InputError(where("format") + ": \"format\" is not \"pourpack-shard\"");
    ShardManifest m;
    for (const char* key : {"version", "study"})
        if (!j[key].is_string()) throw InputError(where(key) + ": \"" + key + "\" is not a string");
    m.version = j["version"].get<std::string>();
    m.study = j["study"].get<std::string>();
    if (m.study != "ensemble" && m.study != "sweep")
        throw InputError(where("study") + ": \"study\" is not \"ensemble\" or \"sweep\"");
    if (!j["key"].is_object()) throw InputError(where("key") + ": \"key\" is not an object");
    m.key = j["key"].dump();
    for (const char* key : {"shard", "shards", "tasks"})
        if (!j[key].is_number_unsigned() || j[key].get<std::uint64_t>() > (std::uint64_t{1} << 40))
            throw InputError(where(key) + ": \"" + key + "\" is not a whole number >= 0");
    m.shard.index = j["shard"].get<std::size_t>();
    m.shard.count = j["shards"].get<std::size_t>();
    m.tasks = j["tasks"].get<std::size_t>();
    if (m.shard.count < 1 || m.shard.count > (std::size_t{1} << 24) || m.shard.index < 1 ||
        m.shard.index > m.shard.count)
        throw InputError(where("shard") + ": shard " + shard_text(m.shard) + " is not I/K with 1 <= I <= K");
    // The block's size first: a manifest's claimed counts are not believed
    // before the file lists that many tasks.
    const json& t = j["shard_tasks"];
    const auto [first, last] = shard_block(m.tasks, m.shard);
    bool same = t.is_array() && t.size() == last - first;
    if (same) m.indices = shard_tasks(m.tasks, m.shard);
    for (std::size_t i = 0; same && i < m.indices.size(); ++i)
        same = t[i].is_number_unsigned() && t[i].get<std::uint64_t>() == m.indices[i] + 1;
    if (!same)
        throw InputError(where("shard_tasks") + ": \"shard_tasks\" are not the tasks of shard " + shard_text(m.shard) +
                         " of " + std::to_string(m.tasks));
    return m;
}

std::string shard_record_path(const std::string& dir, std::size_t task) {
    char name[40];
    std::snprintf(name, sizeof name, "task-%06zu.json", task + 1);
    return (fs::path(dir) / "records" / name).string();
}

namespace {

// Names the first option where two study keys differ: "/key/distribution/radius".
std::string key_difference(const std::string& a, const std::string& b) {
    const json patch = json::diff(json::parse(a), json::parse(b));
    if (patch.empty()) return "";
    const json& op = patch[0];
    std::string path = op.value("path", std::string("/"));
    for (char& c : path)
        if (static_cast<unsigned char>(c) < 0x20) c = '?';  // keys from files: one line
    std::string what = "'" + path.substr(path.find_last_of('/') + 1) + "' (" + path + ")";
    const json ja = json::parse(a);
    const json::json_pointer ptr(op.value("path", std::string("/")));
    const std::string va = ja.contains(ptr) ? ja[ptr].dump() : "absent";
    const std::string vb = op.contains("value") ? op["value"].dump() : "absent";
    return what + " is " + va + " in one and " + vb + " in the other";
}

RunRecord read_record_file(const std::string& path) {
    const std::string text = io::read_text_file(path);
    if (text.empty() || text.back() != '\n' || text.find('\n') != text.size() - 1)
        throw InputError(path + ":1: a record is one line ending in a newline");
    return parse_run_record(std::string_view(text).substr(0, text.size() - 1), path, 1);
}

}  // namespace

ShardFolder::ShardFolder(const std::string& dir, ShardManifest manifest) : dir_(dir), manifest_(std::move(manifest)) {
    if (manifest_.version.empty()) manifest_.version = version;
    manifest_.indices = shard_tasks(manifest_.tasks, manifest_.shard);
    const fs::path mark = fs::path(dir) / "shard.json";
    std::error_code ec;
    if (fs::exists(mark, ec)) {
        const ShardManifest old = read_shard_manifest(mark.string());
        if (old.study != manifest_.study)
            throw InputError("--out: '" + dir + "' holds a shard of a " + old.study + ", not of a " + manifest_.study);
        if (old.version != manifest_.version)
            throw InputError("--out: '" + dir + "' holds a shard of pourpack " + quoted_text(old.version) + ", this is " +
                             quoted_text(manifest_.version));
        if (old.key != manifest_.key)
            throw InputError("--out: '" + dir + "' holds a shard of another " + old.study + ": " +
                             key_difference(old.key, manifest_.key));
        if (old.shard.index != manifest_.shard.index || old.shard.count != manifest_.shard.count ||
            old.tasks != manifest_.tasks)
            throw InputError("--out: '" + dir + "' holds shard " + shard_text(old.shard) + " of " +
                             std::to_string(old.tasks) + " tasks, not " + shard_text(manifest_.shard) + " of " +
                             std::to_string(manifest_.tasks));
        // Read every existing record (strictly) before anything runs.
        for (const std::size_t t : manifest_.indices) {
            const std::string p = shard_record_path(dir, t);
            if (fs::exists(p, ec)) read_record_file(p);
            else missing_.push_back(t);
        }
        fs::create_directories(fs::path(dir) / "records", ec);
        return;
    }
    OutputFolder folder(dir);
    // Not through folder.file(): the manifest and the records stay when a
    // run fails or is killed, so that a rerun resumes.
    io::write_text_file(mark.string(), shard_manifest_json(manifest_));
    fs::create_directories(fs::path(dir) / "records", ec);
    if (ec) throw InputError("--out: cannot create '" + (fs::path(dir) / "records").string() + "': " + ec.message());
    folder.keep();
    missing_ = manifest_.indices;
}

void ShardFolder::record(std::size_t task, const RunRecord& r) const {
    io::write_text_file(shard_record_path(dir_, task), run_record_line(r) + "\n");
}

MergedShards merge_shards(const std::vector<std::string>& dirs) {
    if (dirs.empty()) throw InputError("merge: no shard folders given");
    std::vector<ShardManifest> ms;
    for (const std::string& d : dirs) {
        const fs::path mark = fs::path(d) / "shard.json";
        std::error_code ec;
        if (!fs::exists(mark, ec)) throw InputError("merge: '" + d + "' is not a shard folder (no shard.json)");
        ms.push_back(read_shard_manifest(mark.string()));
    }
    const ShardManifest& first = ms[0];
    std::map<std::size_t, std::size_t> by_index;  // I -> position in dirs
    for (std::size_t i = 0; i < ms.size(); ++i) {
        const ShardManifest& m = ms[i];
        const std::string pair = "'" + dirs[0] + "' and '" + dirs[i] + "'";
        if (m.study != first.study)
            throw InputError("merge: mixed studies: " + pair + " are shards of a " + first.study + " and a " + m.study);
        if (m.version != first.version)
            throw InputError("merge: mixed versions: " + pair + " were made by pourpack " + quoted_text(first.version) +
                             " and " + quoted_text(m.version));
        if (m.key != first.key)
            throw InputError("merge: mixed parameters: " + pair + " belong to different " + first.study + "s: " +
                             key_difference(first.key, m.key));
        if (m.shard.count != first.shard.count || m.tasks != first.tasks)
            throw InputError("merge: mixed shard counts: " + pair + " are shards " + shard_text(first.shard) + " and " +
                             shard_text(m.shard) + " of " + std::to_string(first.tasks) + " and " +
                             std::to_string(m.tasks) + " tasks");
        const auto [it, fresh] = by_index.emplace(m.shard.index, i);
        if (!fresh)
            throw InputError("merge: repeated shard " + shard_text(m.shard) + ": '" + dirs[it->second] + "' and '" +
                             dirs[i] + "'");
    }
    std::string absent;
    for (std::size_t i = 1; i <= first.shard.count; ++i)
        if (!by_index.count(i)) absent += (absent.empty() ? "" : ", ") + std::to_string(i) + "/" +
                                          std::to_string(first.shard.count);
    if (!absent.empty())
        throw InputError("merge: missing shard" + std::string(absent.find(',') != std::string::npos ? "s " : " ") +
                         absent + " (given " + std::to_string(dirs.size()) + " of " +
                         std::to_string(first.shard.count) + ")");
    MergedShards out;
    out.manifest = first;
    out.records.resize(first.tasks);
    for (std::size_t i = 0; i < ms.size(); ++i) {
        std::string lacking;
        std::size_t lack = 0;
        std::error_code ec;
        for (const std::size_t t : ms[i].indices) {
            const std::string p = shard_record_path(dirs[i], t);
            if (!fs::exists(p, ec)) {
                if (++lack <= 5) lacking += (lacking.empty() ? "" : ", ") + std::to_string(t + 1);
                continue;
            }
            out.records[t] = read_record_file(p);
        }
        if (lack)
            throw InputError("merge: incomplete shard " + shard_text(ms[i].shard) + " in '" + dirs[i] + "': " +
                             std::to_string(lack) + " of its " + std::to_string(ms[i].indices.size()) +
                             " tasks have no record (" + lacking + (lack > 5 ? ", ..." : "") +
                             "); rerun its command to resume it");
    }
    return out;
}

}  // namespace pourpack
