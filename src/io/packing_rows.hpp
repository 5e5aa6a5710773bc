// The rows of the packing's own files (particles.csv, contacts.mtx,
// particles.npy, contacts.npy), a range at a time: the one formatting that
// the whole-packing writers (io.hpp, npy.hpp) and the files streamed while a
// deposition runs (packing_stream.hpp) share, so that both give the same
// bytes. Private to the io/ sources.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/atomic_file.hpp"
#include "pourpack/contacts.hpp"

namespace pourpack::io::detail {

/// The header line of particles.csv, with its '\n'.
std::string particles_csv_header(int dimension);
/// Particles [first, first + count) of arrays that start at particle
/// `first` (z null for discs): "id,x,y,r" / "id,x,y,z,r" rows, id 1-based.
void put_particle_rows_csv(AtomicFile& file, std::size_t first, std::size_t count, const double* x, const double* y,
                           const double* z, const double* r);
/// The header of contacts.mtx: banner, comment, size line.
std::string mtx_header(std::uint64_t discs, std::uint64_t nodes, std::uint64_t edges, int dimension);
/// "row col" lines, 1-based.
void put_edge_rows_mtx(AtomicFile& file, const Edge* edges, std::size_t count);

/// Rows (id, x, y[, z], r) of float64, as put_particle_rows_csv.
void put_particle_rows_npy(AtomicFile& file, std::size_t first, std::size_t count, const double* x, const double* y,
                           const double* z, const double* r);
/// The dtype of contacts.npy for a graph of `nodes` nodes ("<i4", or "<u4"
/// past 2^31 - 1 nodes).
const char* contacts_npy_descr(std::uint64_t nodes);
/// Rows (row, col), 1-based, of 32-bit integers.
void put_edge_rows_npy(AtomicFile& file, const Edge* edges, std::size_t count);

}  // namespace pourpack::io::detail
