// MpiJob with MPI: the only translation unit that includes <mpi.h>.
// The C API only: no MPI C++ bindings (removed from MPI-3, and OpenMPI's
// would need libmpi_cxx).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "pourpack/cluster.hpp"

namespace pourpack {

bool mpi_built() noexcept { return true; }

namespace {
void check(int rc, const char* what) {
    if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
}  // namespace

MpiJob::MpiJob() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) throw std::logic_error("MpiJob: MPI is already initialised");
    // Worker threads (--threads) never call MPI: the main thread does all of it.
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiJob::~MpiJob() { MPI_Finalize(); }

namespace {

/// Rank order texts from their lengths and the concatenated bytes.
std::vector<std::string> split_texts(const std::string& all, const std::vector<int>& lengths,
                                     const std::vector<int>& offsets) {
    std::vector<std::string> out;
    for (std::size_t r = 0; r < lengths.size(); ++r)
        out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
    return out;
}

/// Offsets of the texts of `lengths`, checked against MPI's int counts.
std::vector<int> text_offsets(const std::vector<int>& lengths, std::size_t& total_out) {
    std::vector<int> offsets(lengths.size());
    long long total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
        offsets[r] = static_cast<int>(total);
        total += lengths[r];
        if (total > INT32_MAX) throw std::runtime_error("MPI: the gathered texts exceed 2 GB");
    }
    total_out = static_cast<std::size_t>(total);
    return offsets;
}

int text_length(const std::string& mine) {
    if (mine.size() > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error("MPI: a rank's text exceeds 2 GB");
    return static_cast<int>(mine.size());
}

}  // namespace

std::vector<std::string> MpiJob::gather(const std::string& mine) const {
    const int length = text_length(mine);
    std::vector<int> lengths(rank_ == 0 ? static_cast<std::size_t>(size_) : 0);
    check(MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    std::size_t total = 0;
    const std::vector<int> offsets = text_offsets(lengths, total);
    std::string all(total, '\0');
    check(MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0,
                      MPI_COMM_WORLD),
          "MPI_Gatherv");
    return split_texts(all, lengths, offsets);
}

std::vector<std::string> MpiJob::all_gather(const std::string& mine) const {
    const int length = text_length(mine);
    std::vector<int> lengths(static_cast<std::size_t>(size_));
    check(MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
    std::size_t total = 0;
    const std::vector<int> offsets = text_offsets(lengths, total);
    std::string all(total, '\0');
    check(MPI_Allgatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                         MPI_COMM_WORLD),
          "MPI_Allgatherv");
    return split_texts(all, lengths, offsets);
}

bool MpiJob::all(bool ok) const {
    int mine = ok ? 1 : 0, every = 0;
    check(MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD), "MPI_Allreduce");
    return every != 0;
}

}  // namespace pourpack
