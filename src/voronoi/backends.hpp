// The two tessellation back ends behind VoronoiTessellation (voronoi.hpp):
// each fills the cells' faces (always: neighbour and extent; the vertices
// when asked), every cell's measure and whether it holds its centre. Private
// to src/voronoi.
#pragma once

#include <cstdint>
#include <vector>

#include "pourpack/packing.hpp"
#include "pourpack/voronoi.hpp"

namespace pourpack::voronoi_detail {

struct CellOutput {
    VoronoiCells cells;
    std::vector<double> measure;
    std::vector<std::uint8_t> holds_centre;
    double periodic_band = 0.0;
};

/// 2D, CGAL's regular triangulation (laguerre_2d.cpp, the one CGAL unit):
/// the box [0, width] x [0, height], x periodic when the box is.
void laguerre_2d(const Packing& packing, double height, bool keep_vertices, CellOutput& out);

/// 3D, voro++ (radical_3d.cpp): the box [0, width] x [0, depth] x [0, height],
/// x and y periodic when the box is.
void radical_3d(const Packing& packing, double height, bool keep_vertices, CellOutput& out);

/// A wall as a face neighbour.
constexpr std::int64_t wall_neighbour(Wall w) noexcept { return -1 - static_cast<std::int64_t>(w); }

}  // namespace pourpack::voronoi_detail
