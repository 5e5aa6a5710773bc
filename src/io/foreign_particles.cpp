// What the readers of packings made elsewhere share (foreign_particles.hpp),
// and how a particle file's format is recognised (foreign.hpp).

#include "io/foreign_particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "io/number_text.hpp"

namespace pourpack::io {

namespace detail {

namespace {

using pourpack::detail::text_17g;

constexpr const char* kAxis[3] = {"x", "y", "z"};

}  // namespace

std::size_t split_words(std::string_view line, std::string_view* fields, std::size_t max) noexcept {
    std::size_t count = 0, at = 0;
    const std::size_t n = line.size();
    for (;;) {
        while (at < n && (line[at] == ' ' || line[at] == '\t')) ++at;
        if (at == n) return count;
        if (count == max) return max + 1;
        const std::size_t start = at;
        while (at < n && line[at] != ' ' && line[at] != '\t') ++at;
        fields[count++] = line.substr(start, at - start);
    }
}

double finite_number(std::string_view text, const std::string& path, std::size_t line, const std::string& what) {
    std::string_view t = text;
    if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
    double v = 0.0;
    if (!parse_double(t, v)) bad_line(path, line, what + " " + quote(text) + " is not a number");
    if (!std::isfinite(v)) bad_line(path, line, what + " " + quote(text) + " is not finite");
    return v;
}

std::uint64_t id_number(std::string_view text, const std::string& path, std::size_t line) {
    std::uint64_t v = 0;
    if (!parse_uint(text, v)) bad_line(path, line, "id " + quote(text) + " is not a whole number >= 0");
    return v;
}

std::uint64_t count_number(std::string_view text, const std::string& path, std::size_t line, const std::string& what,
                           std::uint64_t max) {
    std::uint64_t v = 0;
    if (!parse_uint(text, v)) bad_line(path, line, what + " " + quote(text) + " is not a whole number >= 0");
    if (v > max) bad_line(path, line, what + " " + std::to_string(v) + " is more than " + std::to_string(max));
    return v;
}

bool same_name(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

void ParticleColumns::reserve(std::uint64_t count, std::size_t bytes) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(count, bytes / 8 + 1));
    if (has_ids) ids.reserve(n);
    for (int a = 0; a < (has_z ? 3 : 2); ++a) c[static_cast<std::size_t>(a)].reserve(n);
    r.reserve(n);
}

ForeignParticles finish_particles(ParticleColumns&& in, const std::optional<FileBox>& box,
                                  const ForeignReadOptions& options, const std::string& path) {
    const std::size_t n = in.r.size();
    // The dimension: as asked, else 2 without a z column or when every z is
    // the same (a 2D packing written with z = 0), else 3.
    bool flat = true;
    if (in.has_z)
        for (std::size_t i = 1; i < n && flat; ++i) flat = in.c[2][i] == in.c[2][0];
    int dim = !in.has_z || flat ? 2 : 3;
    if (options.dimension) {
        if (*options.dimension == 3 && !in.has_z)
            throw InputError(path + ": dimension 3 asked for, but the file has no z coordinates");
        if (*options.dimension == 2 && !flat) {
            std::size_t i = 1;
            while (in.c[2][i] == in.c[2][0]) ++i;
            throw InputError(path + ": dimension 2 asked for, but z varies (particle " + std::to_string(i + 1) + " at z = " +
                             text_17g(in.c[2][i]) + ", particle 1 at z = " + text_17g(in.c[2][0]) + ")");
        }
        dim = *options.dimension;
    }

    ForeignParticles out;
    out.packing.box.dimension = dim;
    if (box) {
        // The axes the box needs: x, y (2D) or x, y, z (3D), each of a
        // finite positive extent; gravity along the last one.
        if (dim == 3 && !box->has_z)
            throw InputError(path + " line " + std::to_string(box->line) + ": the " + box->source +
                             " has no z extent, and the particles are spheres (3D)");
        Container c;
        c.dimension = dim;
        double extent[3] = {0.0, 0.0, 0.0};
        for (int a = 0; a < dim; ++a) {
            const auto k = static_cast<std::size_t>(a);
            extent[a] = box->hi[k] - box->lo[k];
            if (!std::isfinite(extent[a]) || !(extent[a] > 0.0))
                throw InputError(path + " line " + std::to_string(box->line) + ": the " + box->source + " gives " +
                                 kAxis[a] + " an extent of " + text_17g(extent[a]) + ", not a finite positive number");
        }
        c.width = extent[0];
        if (dim == 3) {
            c.depth = extent[1];
            c.height = extent[2];
        } else {
            c.height = extent[1];
        }
        const bool side0 = box->periodic[0];
        const bool side1 = dim == 3 && box->periodic[1];
        const bool up = box->periodic[static_cast<std::size_t>(dim - 1)];
        if (up) {
            out.box_problem = "the " + box->source + " is periodic along " + kAxis[dim - 1] +
                              ", the axis of gravity, which pourpack's boxes never are";
        } else if (dim == 3 && side0 != side1) {
            out.box_problem = std::string("the ") + box->source + " is periodic along " + (side0 ? "x" : "y") +
                              " only; pourpack's boxes are periodic along both side axes or neither";
        } else {
            c.periodic = side0;
            check_box(c, path + " line " + std::to_string(box->line) + " (" + box->source + ")");
            out.box = c;
            out.box_source = box->source;
        }
        for (int a = 0; a < dim; ++a) {
            const double lo = box->lo[static_cast<std::size_t>(a)];
            if (lo != 0.0)
                for (double& v : in.c[static_cast<std::size_t>(a)]) v -= lo;
        }
    }

    // Id order (the file's order is arbitrary in a LAMMPS dump); ids unique.
    std::vector<std::size_t> order;
    if (in.has_ids && !std::is_sorted(in.ids.begin(), in.ids.end())) {
        order.resize(n);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in.ids[a] < in.ids[b]; });
    }
    auto at = [&](std::size_t i) { return order.empty() ? i : order[i]; };
    if (in.has_ids) {
        for (std::size_t i = 1; i < n; ++i)
            if (in.ids[at(i)] == in.ids[at(i - 1)])
                throw InputError(path + ": id " + std::to_string(in.ids[at(i)]) + " is given to two particles");
    }
    Packing& p = out.packing;
    p.reserve(n);
    const int axes = dim;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = at(i);
        if (axes == 3)
            p.push_back(in.c[0][k], in.c[1][k], in.c[2][k], in.r[k]);
        else
            p.push_back(in.c[0][k], in.c[1][k], in.r[k]);
    }
    if (in.has_ids) {
        out.ids.resize(n);
        for (std::size_t i = 0; i < n; ++i) out.ids[i] = in.ids[at(i)];
    }
    return out;
}

}  // namespace detail

const char* format_name(ParticleFileFormat format) {
    switch (format) {
        case ParticleFileFormat::Csv: return "CSV";
        case ParticleFileFormat::Npy: return "npy";
        case ParticleFileFormat::ExtXyz: return "extended XYZ";
        case ParticleFileFormat::LammpsDump: return "LAMMPS dump";
    }
    return "?";
}

ParticleFileFormat particle_file_format(const std::string& path) {
    const std::string name = [&] {
        std::string s = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
        for (char& ch : s)
            if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
        return s;
    }();
    auto ends = [&](std::string_view tail) {
        return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (ends(".csv")) return ParticleFileFormat::Csv;
    if (ends(".npy")) return ParticleFileFormat::Npy;
    if (ends(".xyz") || ends(".extxyz")) return ParticleFileFormat::ExtXyz;
    if (ends(".dump") || ends(".lammpstrj") || name.rfind("dump.", 0) == 0) return ParticleFileFormat::LammpsDump;
    // By its first bytes.
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) throw InputError("cannot read '" + path + "'");
    char head[64] = {};
    const std::size_t got = std::fread(head, 1, sizeof head - 1, f);
    std::fclose(f);
    std::string_view h(head, got);
    if (h.substr(0, 6) == "\x93NUMPY") return ParticleFileFormat::Npy;
    if (h.substr(0, 3) == "\xEF\xBB\xBF") h.remove_prefix(3);
    std::size_t s = 0;
    while (s < h.size() && (h[s] == ' ' || h[s] == '\t')) ++s;
    h.remove_prefix(s);
    if (h.substr(0, 5) == "ITEM:") return ParticleFileFormat::LammpsDump;
    if (h.substr(0, 3) == "id,") return ParticleFileFormat::Csv;
    if (!h.empty() && h[0] >= '0' && h[0] <= '9') {
        std::size_t k = 0;
        while (k < h.size() && h[k] >= '0' && h[k] <= '9') ++k;
        while (k < h.size() && (h[k] == ' ' || h[k] == '\t' || h[k] == '\r')) ++k;
        if (k < h.size() && h[k] == '\n') return ParticleFileFormat::ExtXyz;
    }
    throw InputError("'" + path +
                     "': not a packing pourpack reads (particles as .csv 'id,x,y[,z],r', .npy, extended .xyz or a "
                     "LAMMPS .dump)");
}

}  // namespace pourpack::io
