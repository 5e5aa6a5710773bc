// Reading and writing packings (SPEC section 3). Every writer writes to a
// temporary name beside the target and renames it into place, so that a failed
// or interrupted run never leaves a half-written file that looks complete.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::io {

/// particles.csv: header `id,x,y,r`, one row per disc, ids 1..n, numbers as
/// printf("%.17g").
void write_particles_csv(const std::string& path, const Packing& packing);
/// Reads particles.csv into packing.x/y/r (ids must run 1..n in order); the
/// container is left as given. Throws InputError on a malformed file, naming
/// the file and line.
void read_particles_csv(const std::string& path, Packing& packing);

/// contacts.mtx: `%%MatrixMarket matrix coordinate pattern symmetric`, size
/// (n+w) x (n+w) with w = wall_count(dimension) (4 in 2D, 6 in 3D), 1-based,
/// each contact once with row > column, and the comment line
/// `% pourpack: N discs, nodes N+1..N+w = floor,left,right,lid` naming the
/// wall nodes (spheres and floor,left,right,front,back,lid in 3D).
void write_contacts_mtx(const std::string& path, const ContactGraph& graph);
/// Reads any symmetric pattern (or general/integer/real) coordinate Matrix
/// Market file into a graph of n discs and w walls, n = size - w. The
/// dimension (w = 2 * dimension) is the one the file's `% pourpack:` comment
/// names, else `dimension` (2 or 3). Entries are returned with row > col,
/// sorted, duplicates (and explicit zeros of an integer or real matrix)
/// removed. InputError naming the file, the line and the bad value on a
/// malformed file, a diagonal or wall-wall entry, an index out of range or a
/// pourpack comment that does not fit the size line.
ContactGraph read_contacts_mtx(const std::string& path, int dimension = 2);

/// connectivity.txt: the paper's dense (n+4) x (n+4) 0/1 matrix,
/// space-separated, one row per line; with `radius_column`, each row ends
/// with R_i (0 for the wall rows). Loads with MATLAB `load`.
void write_connectivity_txt(const std::string& path, const Packing& packing,
                            const ContactGraph& graph, bool radius_column);

/// trace.csv: the recorded paths, one row per segment,
/// `disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir` (1-based disc and
/// pivot ids, pivot 0 for a fall, kind fall or roll, y0 = inf at the start);
/// spheres: the 23 columns of src/io/trace_csv.cpp. `dimension`: the
/// packing's, whose header the file has even without rows; 0: the paths'
/// (2D when there are none).
void write_trace_csv(const std::string& path, const std::vector<DiscTrace>& traces, int dimension = 0);
/// Reads trace.csv; InputError naming the file and line on a malformed one:
/// segments numbered 1, 2, ... per disc, the first a fall from y0 = inf, a
/// fall with pivot 0 and dir 0, a roll around an earlier disc (pivot < disc)
/// with a positive radius and dir -1 or 1, every other value finite.
std::vector<DiscTrace> read_trace_csv(const std::string& path);

/// Writes `text` to `path` through a temporary file and a rename.
void write_text_file(const std::string& path, const std::string& text);

/// Reads a whole text file; InputError if it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace pourpack::io
