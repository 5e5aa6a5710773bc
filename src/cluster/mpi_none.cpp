// MpiJob without MPI in the build (POURPACK_MPI off): --mpi is bad input.
#include "pourpack/cluster.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

bool mpi_built() noexcept { return false; }

MpiJob::MpiJob() {
    throw InputError("--mpi: this pourpack was built without MPI (install libopenmpi-dev and rebuild with "
                     "-DPOURPACK_MPI=ON)");
}
MpiJob::~MpiJob() = default;
std::vector<std::string> MpiJob::gather(const std::string& mine) const { return {mine}; }
std::vector<std::string> MpiJob::all_gather(const std::string& mine) const { return {mine}; }
bool MpiJob::all(bool ok) const { return ok; }

}  // namespace pourpack
