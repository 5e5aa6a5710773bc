// The contacts and the packing's own files, made while the deposition runs
// (issue 15): particles.csv and contacts.mtx (format "csv"), particles.npy
// and contacts.npy ("npy"). Deposition hands over each block of particles as
// they are placed (DepositionOptions::on_placed); add() copies the block,
// and a second thread finds the block's contacts with the particles before
// it and with the walls (contacts/contact_finder.hpp: final once a particle
// is placed) and formats and writes both, so the two cores work at once and
// no contact pass follows the deposition. finish() appends the walls'
// contacts, writes the headers' counts, known only then, renames the files
// into place and returns the graph: ContactGraph::build's, bit for bit. The
// bytes are those of write_packing_folder() (packing_writer.hpp) for the
// same packing: one formatting (io/packing_rows.hpp) serves both.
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

namespace pourpack {

class PackingStream {
public:
    /// Opens the files of those of `formats` that it writes ("csv",
    /// "npy"; the others are write_packing_folder's), in their order,
    /// in `folder` (each under a temporary name until finish()), for
    /// particles of radius <= rmax in `box` whose contacts are those within
    /// eps (contact radii for `neck`, contacts.hpp). expected_particles: a
    /// guess of their number, for the headers (0: unknown).
    PackingStream(OutputFolder& folder, std::span<const std::string> formats, const Container& box, double eps,
                  double neck, double rmax, std::uint64_t expected_particles);
    /// Without finish(): stops the writer and removes the temporary files.
    ~PackingStream();
    PackingStream(const PackingStream&) = delete;
    PackingStream& operator=(const PackingStream&) = delete;

    /// The next block of particles (first == the particles added so far).
    /// Waits while the writer is several blocks behind (memory stays
    /// bounded); rethrows the writer's error, if it had one.
    void add(const PlacedBlock& block);

    /// Ends the files (the walls' edges, the headers, the renames) and
    /// returns the contacts of all the particles added.
    ContactGraph finish();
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
