// NumPy .npy files of a packing (format version 1.0, little-endian, C order):
// binary, bit-exact, and loaded by numpy without any parsing.
//
//   particles.npy  float64 '<f8', shape (n, 4): id (1..n, as a float), x, y, r
//   contacts.npy   int32 '<i4', shape (m, 2): 1-based (row, col) with
//                  row > col, walls n+1..n+4 (n+6 in 3D) as in contacts.mtx
//                  ('<u4' only if the node count does not fit an int32)
//
// The header is byte-for-byte what numpy 1.24's np.save writes: magic,
// version 1.0, uint16 header length, the dict with sorted keys, room for the
// first axis to grow to 21 digits, spaces and a '\n' so that the data starts
// at a multiple of 64 bytes. Python:
//     p = np.load("particles.npy"); e = np.load("contacts.npy")
//     A = scipy.sparse.coo_matrix((np.ones(len(e)), (e[:, 0] - 1, e[:, 1] - 1)), shape=(n + 4, n + 4))
// Writers go through a temporary file and a rename, like every other writer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::io {

/// particles.npy: '<f8' (n, 4) rows (id, x, y, r). Throws InputError
/// ("cannot write '<path>': ...") when the file cannot be written.
void write_particles_npy(const std::string& path, const Packing& packing);
/// Reads a particles .npy ('<f8', C order, shape (n, 4)) into packing.x/y/r;
/// the container is left as given. Ids must run 1..n in order, every value
/// must be finite and every radius positive. Throws InputError naming the
/// file on a malformed or truncated file (or one with trailing bytes).
void read_particles_npy(const std::string& path, Packing& packing);

/// contacts.npy: (m, 2) 1-based (row, col) pairs, row > col, in the graph's
/// order (sorted by row, then col).
void write_contacts_npy(const std::string& path, const ContactGraph& graph);
/// Reads a contacts .npy ('<i4' or '<u4', C order, shape (m, 2)) of a packing
/// of `discs` discs in a box of `dimension` 2 or 3 (the file holds neither:
/// take them from the particles). Every pair must satisfy
/// discs + wall_count(dimension) >= row > col >= 1 and col <= discs (no
/// wall-wall pair); pairs are sorted and duplicates dropped, as in
/// read_contacts_mtx. Throws InputError naming the file otherwise.
ContactGraph read_contacts_npy(const std::string& path, std::size_t discs, int dimension = 2);

/// The complete header (magic to '\n') that np.save writes for a C-order
/// array of dtype `descr` (e.g. "<f8") and shape (rows, cols). Its size is a
/// multiple of 64.
std::string npy_header(const std::string& descr, std::uint64_t rows, std::uint64_t cols);

}  // namespace pourpack::io
