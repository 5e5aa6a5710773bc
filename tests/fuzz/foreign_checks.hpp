// What the readers of packings made elsewhere (extended XYZ, LAMMPS dump)
// must give for a file they accept, and what the loader and the defect report
// then do with it: finite positions, positive radii, one dimension, ids
// sorted and unique, a sound box or the reason there is none; the loader
// either accepts the file with the box it found or refuses it with a message
// naming the file; the defect counts stay within the particle counts.
#pragma once

#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "pourpack/defects.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/foreign.hpp"

namespace fuzz {

inline void check_foreign(const pourpack::io::ForeignParticles& f) {
    const pourpack::Packing& p = f.packing;
    FUZZ_CHECK(p.dimension() == 2 || p.dimension() == 3);
    FUZZ_CHECK(p.x.size() == p.size() && p.y.size() == p.size());
    FUZZ_CHECK(p.z.size() == (p.dimension() == 3 ? p.size() : 0));
    for (std::size_t i = 0; i < p.size(); ++i) {
        FUZZ_CHECK(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.r[i]));
        if (p.dimension() == 3) FUZZ_CHECK(std::isfinite(p.z[i]));
        FUZZ_CHECK(p.r[i] > 0.0);
    }
    FUZZ_CHECK(f.ids.empty() || f.ids.size() == p.size());
    for (std::size_t i = 1; i < f.ids.size(); ++i) FUZZ_CHECK(f.ids[i - 1] < f.ids[i]);
    FUZZ_CHECK(f.frame >= 1);
    if (f.box) {
        FUZZ_CHECK(f.box->dimension == p.dimension());
        FUZZ_CHECK(std::isfinite(f.box->width) && f.box->width > 0.0);
        FUZZ_CHECK(std::isfinite(f.box->height) && f.box->height > 0.0);
        if (p.dimension() == 3) FUZZ_CHECK(std::isfinite(f.box->depth) && f.box->depth > 0.0);
        FUZZ_CHECK(!f.box_source.empty() && f.box_problem.empty());
    } else {
        FUZZ_CHECK(f.box_source.empty());
    }
}

/// The loader on the same file (with a box from the options when the file
/// gives none), then the defect report.
inline void check_loaded(const std::string& path, const pourpack::io::ForeignParticles& f) {
    pourpack::FolderLoadOptions o;
    if (!f.box) {
        o.width = 100.0;
        o.height = 100.0;
        if (f.packing.dimension() == 3) o.depth = 100.0;
    }
    pourpack::LoadedFolder l;
    if (!accepts(path, [&] { l = pourpack::load_packing(path, o); })) return;
    FUZZ_CHECK(l.foreign && l.packing.size() == f.packing.size());
    FUZZ_CHECK(l.graph.discs() == l.packing.size());
    const pourpack::Packing& p = l.packing;
    for (int a = 0; a < p.dimension(); ++a)
        if (p.box.wraps(a))
            for (double v : p.coord(a)) FUZZ_CHECK(v >= 0.0 && v < p.box.extent(a));
    const pourpack::DefectReport d = pourpack::find_defects(p);
    FUZZ_CHECK(d.particles == p.size());
    FUZZ_CHECK(d.coincident_pairs <= d.overlapping_pairs);
    FUZZ_CHECK(d.outside <= p.size());
    if (d.overlapping_pairs) FUZZ_CHECK(d.worst_overlap > 0.0 && d.worst_pair[0] < d.worst_pair[1] && d.worst_pair[1] < p.size());
    if (d.outside) FUZZ_CHECK(d.worst_outside >= 0.0 && d.worst_outside_particle < p.size());
    const std::string text = pourpack::describe(d, l.ids);
    FUZZ_CHECK(!text.empty() && text.find('\n') == std::string::npos);
}

}  // namespace fuzz
