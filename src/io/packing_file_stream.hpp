// A packing's own files read a row at a time through a fixed buffer, for
// the streamed validator (validate_streamed.hpp): particles.csv /
// particles.npy and contacts.mtx / contacts.npy. Each reader makes the same
// checks as the whole-file reader of io.hpp / npy.hpp and throws the same
// InputError texts (tests/fuzz/fuzz_packing_file_stream.cpp compares them),
// except that it hands the edges over in file order: sorting and dropping
// duplicates, which the whole-file readers do, is the caller's. Private to
// src/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "pourpack/contacts.hpp"

namespace pourpack::io::detail {

/// particles.csv or particles.npy (by the name's extension), the rows in order.
class ParticleFileReader {
public:
    explicit ParticleFileReader(const std::string& path);
    ~ParticleFileReader();
    ParticleFileReader(const ParticleFileReader&) = delete;
    ParticleFileReader& operator=(const ParticleFileReader&) = delete;

    /// 2 or 3, from the header.
    int dimension() const noexcept;
    /// The row count the header declares (npy; checked against the file
    /// size), or -1 (csv: unknown before the end).
    std::int64_t declared_count() const noexcept;
    /// The next particle: its centre c[0..dimension) and radius; false at
    /// the end (after which the file has been checked whole).
    bool next(double* c, double& r);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

/// contacts.mtx or contacts.npy (by the name's extension). `discs` is the
/// particle count (needed by .npy, which does not hold it) and `dimension`
/// the box's (a .mtx file's pourpack comment may say otherwise: dimension()).
class ContactFileReader {
public:
    ContactFileReader(const std::string& path, std::uint64_t discs, int dimension);
    ~ContactFileReader();
    ContactFileReader(const ContactFileReader&) = delete;
    ContactFileReader& operator=(const ContactFileReader&) = delete;

    std::uint64_t nodes() const noexcept;
    std::uint64_t discs() const noexcept;  ///< nodes - walls
    int dimension() const noexcept;
    /// The number of the entry last returned (a line of .mtx, a row of
    /// .npy), for messages.
    std::string where() const;
    /// The next entry, as row > col, 0-based (explicit zeros of an integer
    /// or real .mtx skipped); false at the end.
    bool next(Edge& e);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace pourpack::io::detail
