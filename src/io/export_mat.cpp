// MATLAB v5 .mat through matio: P, C (sparse), walls, wall_nodes and params
// (export.hpp). matio writes to the hidden temporary name; the file is renamed
// into place only once matio has closed it without an error.

#include <matio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/export_common.hpp"
#include "memory/huge_pages.hpp"
#include "pourpack/error.hpp"
#include "pourpack/export.hpp"
#include "pourpack/version.hpp"

namespace pourpack::io {

namespace {

// matio reports errors through a log function (by default on stderr): keep
// the last message for our one-line error instead.
thread_local std::string matio_message;
void matio_log(int /*level*/, char* message) { matio_message = message != nullptr ? message : ""; }

struct VarDeleter {
    void operator()(matvar_t* v) const noexcept { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

/// The temporary file: removed unless renamed into place.
class TemporaryFile {
public:
    explicit TemporaryFile(std::string path)
        : path_(std::move(path)), temp_(detail::temporary_path(path_, static_cast<long long>(::getpid()))) {}
    ~TemporaryFile() {
        if (!committed_) std::remove(temp_.c_str());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::string& temp() const noexcept { return temp_; }
    [[noreturn]] void fail(const std::string& reason) const {
        throw InputError("cannot write '" + path_ + "': " + reason);
    }
    void commit() {
        errno = 0;
        if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail(std::strerror(errno));
        committed_ = true;
    }

private:
    std::string path_, temp_;
    bool committed_ = false;
};

Var check(matvar_t* v, const TemporaryFile& file) {
    if (v == nullptr) file.fail("matio: " + (matio_message.empty() ? std::string("out of memory") : matio_message));
    return Var(v);
}

Var scalar(double v, const TemporaryFile& file) {
    size_t dims[2] = {1, 1};
    return check(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &v, 0), file);
}

Var text(const std::string& s, const TemporaryFile& file) {
    size_t dims[2] = {1, s.size()};
    return check(Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(s.data()), 0), file);
}

// The copies matio writes from are large fresh arrays: on huge pages, far
// fewer page faults (memory/huge_pages.hpp).
template <class T>
using Array = std::vector<T, pourpack::detail::HugePageAllocator<T>>;

/// MAT v5 sizes are 32-bit: a variable over 4 GiB cannot be written.
void check_size(double bytes, const char* name, const TemporaryFile& file) {
    if (bytes >= 4294967295.0 - 1024.0)
        file.fail(std::string("variable ") + name + " would exceed the 4 GiB limit of MAT v5; use --to vtp");
}

}  // namespace

void write_mat(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box,
               const ExportMetadata& metadata) {
    detail::check_export(path, packing, graph, box);
    Mat_LogInitFunc("pourpack", matio_log);
    matio_message.clear();
    TemporaryFile file(path);

    const std::size_t n = packing.size();
    const int d = box.dimension;
    const std::size_t cols = static_cast<std::size_t>(d) + 2;
    const std::size_t nodes = graph.nodes();
    const std::size_t nnz = 2 * graph.edges().size();
    check_size(8.0 * static_cast<double>(n) * static_cast<double>(cols), "P", file);
    check_size(12.0 * static_cast<double>(nnz) + 4.0 * static_cast<double>(nodes), "C", file);
    if (nodes >= std::numeric_limits<std::int32_t>::max()) file.fail("too many nodes for MAT v5");

    // P, column-major: id, x, y, (z,) r.
    Array<double> p(n * cols);
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<double>(i + 1);
    if (n > 0) {  // (memcpy wants valid pointers, which empty vectors need not have)
        for (int a = 0; a < d; ++a) std::memcpy(p.data() + n * static_cast<std::size_t>(1 + a), packing.coord(a).data(), 8 * n);
        std::memcpy(p.data() + n * (cols - 1), packing.r.data(), 8 * n);
    }

    // C as compressed sparse columns, both triangles. Edges are sorted by
    // (row, col) with row > col, so filling in edge order keeps every
    // column's rows ascending: column c first gets its rows below c (edges
    // of row c, by ascending col), then those above (later edges).
    Array<mat_uint32_t> jc(nodes + 1, 0), ir(nnz);
    for (const Edge& e : graph.edges()) {
        ++jc[e.row + 1];
        ++jc[e.col + 1];
    }
    for (std::size_t c = 0; c < nodes; ++c) jc[c + 1] += jc[c];
    Array<mat_uint32_t> next(jc.begin(), jc.end() - 1);
    for (const Edge& e : graph.edges()) {
        ir[next[e.row]++] = e.col;
        ir[next[e.col]++] = e.row;
    }
    Array<double> ones(nnz, 1.0);
    mat_sparse_t sparse{};
    sparse.nzmax = static_cast<mat_uint32_t>(nnz);
    sparse.ir = ir.data();
    sparse.nir = static_cast<mat_uint32_t>(nnz);
    sparse.jc = jc.data();
    sparse.njc = static_cast<mat_uint32_t>(nodes + 1);
    sparse.ndata = static_cast<mat_uint32_t>(nnz);
    sparse.data = ones.data();

    std::vector<Var> vars;
    {
        size_t dims[2] = {n, cols};
        vars.push_back(check(Mat_VarCreate("P", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, p.data(), MAT_F_DONT_COPY_DATA), file));
    }
    {
        size_t dims[2] = {nodes, nodes};
        vars.push_back(check(Mat_VarCreate("C", MAT_C_SPARSE, MAT_T_DOUBLE, 2, dims, &sparse, MAT_F_DONT_COPY_DATA), file));
    }
    const auto walls = box.walls();
    {
        size_t dims[2] = {walls.size(), 1};
        Var cell = check(Mat_VarCreate("walls", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), file);
        std::vector<double> wall_nodes;
        for (std::size_t k = 0; k < walls.size(); ++k) {
            Mat_VarSetCell(cell.get(), static_cast<int>(k), text(box.name_of(walls[k]), file).release());
            wall_nodes.push_back(static_cast<double>(graph.wall_node(walls[k])) + 1.0);
        }
        vars.push_back(std::move(cell));
        vars.push_back(check(Mat_VarCreate("wall_nodes", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, wall_nodes.data(), 0), file));
    }
    {
        std::vector<std::pair<const char*, Var>> fields;
        fields.emplace_back("n", scalar(static_cast<double>(n), file));
        fields.emplace_back("dimension", scalar(d, file));
        fields.emplace_back("width", scalar(box.width, file));
        fields.emplace_back("height", scalar(box.height, file));  // Inf: an open top
        if (d == 3) fields.emplace_back("depth", scalar(box.depth, file));
        // A cylinder (width = depth: its bounding box); a box has no such fields.
        if (d == 3 && box.cylinder) {
            fields.emplace_back("container", text("cylinder", file));
            fields.emplace_back("cyl_radius", scalar(box.cyl_radius, file));
        }
        {
            size_t dims[2] = {1, 1};
            mat_uint8_t periodic = box.periodic ? 1 : 0;
            fields.emplace_back("periodic", check(Mat_VarCreate(nullptr, MAT_C_UINT8, MAT_T_UINT8, 2, dims, &periodic,
                                                                MAT_F_LOGICAL),
                                                  file));
        }
        fields.emplace_back("eps", scalar(metadata.eps, file));
        fields.emplace_back("neck", scalar(metadata.neck, file));
        if (metadata.seed) {
            size_t dims[2] = {1, 1};
            mat_uint64_t seed = *metadata.seed;
            fields.emplace_back("seed", check(Mat_VarCreate(nullptr, MAT_C_UINT64, MAT_T_UINT64, 2, dims, &seed, 0), file));
        }
        if (metadata.rmin) fields.emplace_back("rmin", scalar(*metadata.rmin, file));
        if (metadata.rmax) fields.emplace_back("rmax", scalar(*metadata.rmax, file));
        if (!metadata.distribution.empty()) fields.emplace_back("distribution", text(metadata.distribution, file));
        std::vector<const char*> names;
        for (const auto& f : fields) names.push_back(f.first);
        names.push_back(nullptr);  // matio's list ends with a null
        size_t dims[2] = {1, 1};
        Var params = check(Mat_VarCreateStruct2("params", 2, dims, names.data()), file);
        for (auto& f : fields) Mat_VarSetStructFieldByName(params.get(), f.first, 0, f.second.release());
        vars.push_back(std::move(params));
    }

    errno = 0;
    if (std::FILE* probe = std::fopen(file.temp().c_str(), "wb"); probe != nullptr)
        std::fclose(probe);
    else
        file.fail(std::strerror(errno));
    const std::string header = std::string("MATLAB 5.0 MAT-file, written by pourpack ") + version;
    mat_t* mat = Mat_CreateVer(file.temp().c_str(), header.c_str(), MAT_FT_MAT5);
    if (mat == nullptr) file.fail("matio: " + matio_message);
    for (const Var& v : vars) {
        if (Mat_VarWrite(mat, v.get(), MAT_COMPRESSION_NONE) != 0) {
            Mat_Close(mat);
            file.fail(std::string("matio: writing ") + v->name + " failed" +
                      (matio_message.empty() ? "" : ": " + matio_message));
        }
    }
    if (Mat_Close(mat) != 0) file.fail("matio: closing failed" + (matio_message.empty() ? "" : ": " + matio_message));
    file.commit();
}

}  // namespace pourpack::io
