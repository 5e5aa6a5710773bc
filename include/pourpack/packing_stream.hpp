// The contacts and the packing's own files, made while the deposition runs
// (issue 15): particles.csv and contacts.mtx (format "csv"), particles.npy
// and contacts.npy ("npy"). Deposition hands over each block of particles as
// they are placed (DepositionOptions::on_placed); add() copies the block,
// and a second thread finds the block's contacts with the particles before
// it and with the walls (contacts/contact_finder.hpp: final once a particle
// is placed) and formats and writes both, so the two cores work at once and
// no contact pass follows the deposition. finish() appends the walls'
// contacts, writes the headers' counts, known only then, and renames the
// files into place; graph() is then ContactGraph::build's, bit for bit. The
// bytes are those of write_packing_folder() (packing_writer.hpp) for the
// same packing: one formatting (io/packing_rows.hpp) serves both.
//
// Streaming (evict()): a particle that no later drop can reach is final,
// with its contacts; the stream then forgets it, once its rows are written,
// and lets the deposition forget it too (Evictable), so that memory follows
// the pile's surface, not the particle count. Which particles are final is
// proven in docs/algorithm.md ("Streaming"): the free space a particle of
// the smallest size can reach from above, flood-filled on voxels
// (streaming/reachable_floor.hpp), bounds every later centre from below.
// summary.json's figures then come from StreamedFigures
// (packing_figures.hpp), equal to those of the whole packing.
//
// The headers are reserved at the start from a guess of the counts: a .npy
// header has room for any count (numpy's growth padding), a Matrix Market
// size line is as long as its numbers, so a guess with the wrong number of
// digits costs one move of the file's body at the end, nothing else.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/output_folder.hpp"
#include "pourpack/packing_figures.hpp"

namespace pourpack {

class PackingStream {
public:
    /// Opens the files of those of `formats` that it writes ("csv",
    /// "npy"; the others are write_packing_folder's), in their order,
    /// in `folder` (each under a temporary name until finish()), for
    /// particles of radius <= rmax in `box` whose contacts are those within
    /// eps (contact radii for `neck`, contacts.hpp). expected_particles: a
    /// guess of their number, for the headers (0: unknown).
    /// evict: stream (evict() below), for particles of radius >= rmin and
    /// a summary whose interior zone is `zone` (units of Rmax).
    struct Eviction {
        double rmin = 0.0;
        double zone = 4.0;
        /// Particles held before any is forgotten (at least
        /// kMinStreamWindow): memory for less work on the second thread.
        std::size_t min_window = std::size_t{1} << 20;
    };
    /// The smallest window: more particles than a dense matrix is written
    /// for (dense_by_default), so a run that forgets any has none.
    static constexpr std::size_t kMinStreamWindow = 16384;
    PackingStream(OutputFolder& folder, std::span<const std::string> formats, const Container& box, double eps,
                  double neck, double rmax, std::uint64_t expected_particles, const Eviction* evict = nullptr);
    /// Without finish(): stops the writer and removes the temporary files.
    ~PackingStream();
    PackingStream(const PackingStream&) = delete;
    PackingStream& operator=(const PackingStream&) = delete;

    /// The next block of particles (first == the particles added so far).
    /// Waits while the writer is several blocks behind (memory stays
    /// bounded); rethrows the writer's error, if it had one.
    void add(const PlacedBlock& block);

    /// Ends the files (the walls' edges, the headers, the renames).
    void finish();
    /// After finish() without eviction, once: the contacts of all the
    /// particles added (built on demand: a caller that needs only the figures takes
    /// coordination(), contact_count() and wall_counts() instead).
    ContactGraph graph();
    /// After finish() without eviction: each particle's coordination
    /// (particle-particle contacts), in id order.
    std::span<const std::uint32_t> coordination() const;
    /// After finish(): the contacts, walls' included (the graph's edges).
    std::size_t contact_count() const noexcept;
    /// After finish(): the contacts with each wall.
    WallCounts wall_counts() const noexcept;
    /// Streaming: the particles the deposition may forget now (thread-safe;
    /// DepositionOptions::evictable).
    Evictable evictable() const;
    /// Whether any particle was evicted (then take_particles() is refused).
    bool evicted() const noexcept;
    /// After finish() with evicted(): the figures of summary.json.
    const PackingFigures& figures() const;
    /// The most particles held at once (the finder's window; all of them
    /// without eviction).
    std::size_t peak_window() const noexcept;
    /// After finish(): the particles added, in a packing of box `box` (the
    /// stream's copy, moved out: the only whole one when the deposition
    /// keeps none, DepositionOptions::keep_particles).
    Packing take_particles(const Container& box);

    /// The files written for `format`, in order (empty if it is not one of
    /// this stream's).
    std::vector<std::string> names(std::string_view format) const;
    /// Seconds the second thread spent finding contacts.
    double contact_seconds() const noexcept;
    /// Seconds it spent formatting and writing, and finish() did.
    double write_seconds() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pourpack
