// Extended XYZ (as OVITO and ASE write it), read from the format's definition:
//
//   N                                   the particle count of the frame
//   Lattice="L 0 0 0 H 0 0 0 T" Properties=id:I:1:pos:R:3:radius:R:1 ...
//   id x y z r                          N lines, whitespace-separated
//
// and then the next frame, if any. The second line is key=value pairs, a
// value in "..." (or {...}) when it holds spaces; `Properties` names the
// columns as name:type:count triples (type S, R, I or L) in any order; the
// position (`pos`, 2 or 3 columns) and the radius (`radius`, or `diameter`)
// are needed, `id` is used when there, the rest is skipped. `Lattice` (three
// cell vectors, orthogonal here), `Origin` and `pbc` give the box. Without
// Properties the file is a plain XYZ: `species x y z radius`.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/foreign_particles.hpp"
#include "pourpack/error.hpp"
#include "pourpack/foreign.hpp"

namespace pourpack::io {

using detail::bad_line;
using detail::quote;

namespace {

using detail::kMaxColumns;
using detail::kMaxParticles;

struct KeyValue {
    std::string key, value;
};

bool blank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

bool mentions(std::string_view line, std::string_view key) {
    for (std::size_t i = 0; i + key.size() <= line.size(); ++i)
        if (detail::same_name(line.substr(i, key.size()), key)) return true;
    return false;
}

/// The key=value pairs of an extended XYZ comment line. A key alone counts
/// as key=T (extxyz's flags).
std::vector<KeyValue> key_values(std::string_view line, const std::string& path, std::size_t k) {
    std::vector<KeyValue> out;
    std::size_t i = 0;
    const std::size_t n = line.size();
    auto space = [&](char c) { return c == ' ' || c == '\t'; };
    for (;;) {
        while (i < n && space(line[i])) ++i;
        if (i == n) return out;
        if (out.size() == kMaxColumns) bad_line(path, k, "more than " + std::to_string(kMaxColumns) + " key=value pairs");
        const std::size_t start = i;
        while (i < n && !space(line[i]) && line[i] != '=') ++i;
        KeyValue kv{std::string(line.substr(start, i - start)), "T"};
        if (kv.key.empty() || kv.key.find_first_of("\"{}") != std::string::npos)
            bad_line(path, k, "expected key=value, found " + quote(line.substr(start)));
        if (i < n && line[i] == '=') {
            ++i;
            kv.value.clear();
            if (i < n && (line[i] == '"' || line[i] == '{')) {
                const char close = line[i] == '"' ? '"' : '}';
                const std::size_t open = i++;
                bool closed = false;
                while (i < n) {
                    const char c = line[i++];
                    if (c == '\\' && close == '"' && i < n) {
                        kv.value += line[i++];
                    } else if (c == close) {
                        closed = true;
                        break;
                    } else {
                        kv.value += c;
                    }
                }
                if (!closed) bad_line(path, k, "the value of " + quote(kv.key) + " opens at " + quote(line.substr(open)) +
                                                   " and is never closed");
            } else {
                const std::size_t v = i;
                while (i < n && !space(line[i])) ++i;
                kv.value = std::string(line.substr(v, i - v));
            }
        }
        out.push_back(std::move(kv));
    }
}

/// What one column of a particle line is.
enum class Role { Skip, Id, X, Y, Z, Radius, Diameter };

struct Layout {
    std::vector<Role> roles;
    bool has_ids = false, has_z = false, diameter = false;
    std::string text;  // the columns, for messages
};

Layout plain_layout() {
    Layout l;
    l.roles = {Role::Skip, Role::X, Role::Y, Role::Z, Role::Radius};
    l.has_z = true;
    l.text = "species x y z radius (a plain XYZ)";
    return l;
}

Layout properties_layout(const std::string& value, const std::string& path, std::size_t k) {
    Layout l;
    l.text = "Properties=" + detail::printable(value);
    std::vector<std::string_view> parts;
    std::string_view v(value);
    for (;;) {
        const std::size_t colon = v.find(':');
        parts.push_back(v.substr(0, colon));
        if (colon == std::string_view::npos) break;
        v.remove_prefix(colon + 1);
        if (parts.size() > 3 * kMaxColumns)
            bad_line(path, k, "Properties names more than " + std::to_string(kMaxColumns) + " columns");
    }
    if (parts.size() % 3 != 0)
        bad_line(path, k, "Properties " + quote(value) + " is not name:type:count triples");
    bool pos = false, radius = false;
    for (std::size_t t = 0; t < parts.size(); t += 3) {
        const std::string_view name = parts[t], type = parts[t + 1];
        if (name.empty()) bad_line(path, k, "Properties " + quote(value) + " has an empty name");
        if (type.size() != 1 || std::string_view("SRILsril").find(type[0]) == std::string_view::npos)
            bad_line(path, k, "Properties: the type " + quote(type) + " of " + quote(name) + " is not S, R, I or L");
        const std::uint64_t count =
            detail::count_number(parts[t + 2], path, k, "Properties: the count of " + quote(name), 64);
        if (count == 0) bad_line(path, k, "Properties: the count of " + quote(name) + " is 0");
        if (l.roles.size() + count > kMaxColumns)
            bad_line(path, k, "Properties names more than " + std::to_string(kMaxColumns) + " columns");
        const bool numeric = type[0] == 'R' || type[0] == 'r' || type[0] == 'I' || type[0] == 'i';
        const bool integer = type[0] == 'I' || type[0] == 'i';
        auto claim = [&](bool& seen, const char* what) {
            if (seen) bad_line(path, k, std::string("Properties names ") + what + " twice");
            if (!numeric)
                bad_line(path, k, std::string("Properties: ") + what + " " + quote(name) + " is of type " +
                                      std::string(type) + ", not a number");
            seen = true;
        };
        if (detail::same_name(name, "pos") || detail::same_name(name, "position") ||
            detail::same_name(name, "positions")) {
            claim(pos, "the position");
            if (count != 2 && count != 3)
                bad_line(path, k, "Properties: the position has " + std::to_string(count) + " columns, not 2 or 3");
            l.roles.push_back(Role::X);
            l.roles.push_back(Role::Y);
            if (count == 3) l.roles.push_back(Role::Z);
            l.has_z = count == 3;
        } else if (!radius && count == 1 && (detail::same_name(name, "radius") || detail::same_name(name, "radii"))) {
            claim(radius, "the radius");
            l.roles.push_back(Role::Radius);
            l.diameter = false;
        } else if (!radius && count == 1 && detail::same_name(name, "diameter")) {
            claim(radius, "the radius (as diameter)");
            l.roles.push_back(Role::Diameter);
            l.diameter = true;
        } else if (!l.has_ids && count == 1 && integer && detail::same_name(name, "id")) {
            l.has_ids = true;
            l.roles.push_back(Role::Id);
        } else {
            l.roles.insert(l.roles.end(), count, Role::Skip);
        }
    }
    if (!pos) bad_line(path, k, "Properties " + quote(value) + " has no position (pos:R:3)");
    if (!radius) bad_line(path, k, "Properties " + quote(value) + " has no radius (radius:R:1 or diameter:R:1)");
    return l;
}

/// Lattice (orthogonal), Origin and pbc: the box, or none.
std::optional<detail::FileBox> box_of(const std::vector<KeyValue>& kvs, const std::string& path, std::size_t k) {
    const KeyValue *lattice = nullptr, *origin = nullptr, *pbc = nullptr;
    for (const KeyValue& kv : kvs) {
        if (detail::same_name(kv.key, "Lattice")) lattice = &kv;
        if (detail::same_name(kv.key, "Origin")) origin = &kv;
        if (detail::same_name(kv.key, "pbc")) pbc = &kv;
    }
    if (lattice == nullptr) return std::nullopt;
    std::string_view words[10];
    if (detail::split_words(lattice->value, words, 9) != 9)
        bad_line(path, k, "Lattice " + quote(lattice->value) + " is not 9 numbers (three cell vectors)");
    double m[9];
    for (int i = 0; i < 9; ++i) m[i] = detail::finite_number(words[i], path, k, "Lattice: the number");
    const double scale = std::fabs(m[0]) + std::fabs(m[4]) + std::fabs(m[8]);
    for (int i = 0; i < 9; ++i)
        if (i % 4 != 0 && std::fabs(m[i]) > 1e-12 * scale)
            bad_line(path, k, "Lattice " + quote(lattice->value) +
                                  " is not orthogonal (a triclinic cell); pourpack's boxes are rectangular");
    detail::FileBox box;
    box.line = k;
    box.source = "Lattice";
    if (origin != nullptr) {
        const std::size_t got = detail::split_words(origin->value, words, 3);
        if (got != 3) bad_line(path, k, "Origin " + quote(origin->value) + " is not 3 numbers");
        for (std::size_t a = 0; a < 3; ++a) box.lo[a] = detail::finite_number(words[a], path, k, "Origin: the number");
    }
    for (std::size_t a = 0; a < 3; ++a) box.hi[a] = box.lo[a] + m[4 * a];
    if (pbc != nullptr) {
        if (detail::split_words(pbc->value, words, 3) != 3)
            bad_line(path, k, "pbc " + quote(pbc->value) + " is not 3 flags (T or F)");
        for (std::size_t a = 0; a < 3; ++a) {
            const std::string_view w = words[a];
            if (detail::same_name(w, "T") || detail::same_name(w, "true") || w == "1")
                box.periodic[a] = true;
            else if (!(detail::same_name(w, "F") || detail::same_name(w, "false") || w == "0"))
                bad_line(path, k, "pbc: " + quote(w) + " is not T or F");
        }
    }
    return box;
}

}  // namespace

ForeignParticles read_extxyz(const std::string& path, const ForeignReadOptions& options) {
    if (options.frame == 0) throw InputError(path + ": frame 0 asked for; frames count from 1");
    detail::LineReader reader(path);
    std::string_view line;
    std::uint64_t frame = 0;
    for (;;) {
        // The count line (blank lines between frames and at the end are
        // allowed).
        bool more = reader.next(line);
        if (frame > 0)
            while (more && blank(line)) more = reader.next(line);
        if (!more) {
            if (frame == 0) bad_line(path, 1, "empty file, expected the particle count");
            throw InputError(path + " holds " + std::to_string(frame) + " frame" + (frame == 1 ? "" : "s") +
                             ", frame " + std::to_string(options.frame) + " asked for");
        }
        ++frame;
        const std::size_t count_line = reader.line_number();
        if (frame == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        std::string_view words[2];
        if (detail::split_words(line, words, 1) != 1)
            bad_line(path, count_line, "expected the particle count, found " + quote(line));
        const std::uint64_t n = detail::count_number(words[0], path, count_line, "the particle count", kMaxParticles);
        if (!reader.next(line)) bad_line(path, count_line + 1, "the comment line (second line of the frame) is missing");
        const std::size_t comment_line = reader.line_number();
        if (frame < options.frame) {
            for (std::uint64_t i = 0; i < n; ++i)
                if (!reader.next(line))
                    bad_line(path, reader.line_number() + 1,
                             "frame " + std::to_string(frame) + " ends after " + std::to_string(i) +
                                 " particles, its count says " + std::to_string(n));
            continue;
        }

        // The frame to read.
        const bool extended = mentions(line, "properties=") || mentions(line, "lattice=");
        const std::vector<KeyValue> kvs = extended ? key_values(line, path, comment_line) : std::vector<KeyValue>{};
        Layout layout = plain_layout();
        for (const KeyValue& kv : kvs)
            if (detail::same_name(kv.key, "Properties")) layout = properties_layout(kv.value, path, comment_line);
        const std::optional<detail::FileBox> box = box_of(kvs, path, comment_line);

        detail::ParticleColumns cols;
        cols.has_ids = layout.has_ids;
        cols.has_z = layout.has_z;
        cols.reserve(n, reader.file_size());
        const std::size_t width = layout.roles.size();
        std::vector<std::string_view> fields(width + 1);
        for (std::uint64_t i = 0; i < n; ++i) {
            if (!reader.next(line))
                bad_line(path, reader.line_number() + 1,
                         "the file ends after " + std::to_string(i) + " particles, the count says " + std::to_string(n));
            const std::size_t k = reader.line_number();
            const std::size_t got = detail::split_words(line, fields.data(), width);
            if (got != width)
                bad_line(path, k, "expected " + std::to_string(width) + " columns (" + layout.text + "), found " +
                                      (got > width ? "more" : std::to_string(got)));
            double radius = 0.0;
            std::string_view radius_text;
            for (std::size_t c = 0; c < width; ++c) {
                switch (layout.roles[c]) {
                    case Role::Skip: break;
                    case Role::Id: cols.ids.push_back(detail::id_number(fields[c], path, k)); break;
                    case Role::X: cols.c[0].push_back(detail::finite_number(fields[c], path, k, "x")); break;
                    case Role::Y: cols.c[1].push_back(detail::finite_number(fields[c], path, k, "y")); break;
                    case Role::Z: cols.c[2].push_back(detail::finite_number(fields[c], path, k, "z")); break;
                    case Role::Radius:
                        radius = detail::finite_number(fields[c], path, k, "radius");
                        radius_text = fields[c];
                        break;
                    case Role::Diameter:
                        radius = 0.5 * detail::finite_number(fields[c], path, k, "diameter");
                        radius_text = fields[c];
                        break;
                }
            }
            if (!(radius > 0.0))
                bad_line(path, k, std::string(layout.diameter ? "diameter " : "radius ") + quote(radius_text) +
                                      " is not positive");
            cols.r.push_back(radius);
        }
        // A `dimension=2` or `=3` key (pourpack's own writer gives one) is the
        // hint when the options give none.
        ForeignReadOptions hinted = options;
        for (const KeyValue& kv : kvs)
            if (!options.dimension && detail::same_name(kv.key, "dimension")) {
                if (kv.value != "2" && kv.value != "3")
                    bad_line(path, comment_line, "dimension " + quote(kv.value) + " is not 2 or 3");
                hinted.dimension = kv.value == "2" ? 2 : 3;
            }
        ForeignParticles out = detail::finish_particles(std::move(cols), box, hinted, path);
        out.frame = frame;
        return out;
    }
}

}  // namespace pourpack::io
