#include "pourpack/packing_stream.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "contacts/contact_finder.hpp"
#include "io/atomic_file.hpp"
#include "io/packing_rows.hpp"
#include "pourpack/npy.hpp"

namespace pourpack {

namespace {

// Blocks handed over but not yet written: the bound on the memory the
// stream holds (a block is DepositionOptions' block of particles).
constexpr std::size_t kInFlight = 4;

}  // namespace

struct PackingStream::Impl {
    // A copy of one PlacedBlock, its buffers reused from block to block.
    struct Block {
        std::size_t first = 0, count = 0;
        std::vector<double> x, y, z, r;
    };

    // One streamed file: what it holds and the header reserved at its start.
    struct StreamFile {
        enum Kind { ParticlesCsv, ContactsMtx, ParticlesNpy, ContactsNpy } kind;
        std::string format;
        std::string name;
        std::unique_ptr<io::detail::AtomicFile> file;
        std::size_t head = 0;  // bytes of the header reserved
    };

    int dimension = 2;
    std::vector<StreamFile> files;
    std::size_t particles = 0;  // added so far
    std::unique_ptr<detail::ContactFinder> finder;  // the writer's

    std::mutex mutex;
    std::condition_variable changed;
    std::vector<std::unique_ptr<Block>> ready;  // to write, in order
    std::vector<std::unique_ptr<Block>> spare;
    bool closing = false;
    std::exception_ptr error;
    double busy_s = 0.0, contacts_s = 0.0, finish_s = 0.0;  // contacts_s: part of busy_s
    std::thread writer;

    void write(const Block& b) {
        const double* z = dimension == 3 ? b.z.data() : nullptr;
        const std::size_t e0 = finder->edges().size();
        const auto t0 = std::chrono::steady_clock::now();
        finder->add(b.count, b.x.data(), b.y.data(), z, b.r.data());
        contacts_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const Edge* const edges = finder->edges().data() + e0;
        const std::size_t new_edges = finder->edges().size() - e0;
        for (StreamFile& f : files) {
            io::detail::AtomicFile& out = *f.file;
            switch (f.kind) {
                case StreamFile::ParticlesCsv:
                    io::detail::put_particle_rows_csv(out, b.first, b.count, b.x.data(), b.y.data(), z, b.r.data());
                    break;
                case StreamFile::ContactsMtx: io::detail::put_edge_rows_mtx(out, edges, new_edges); break;
                case StreamFile::ParticlesNpy:
                    io::detail::put_particle_rows_npy(out, b.first, b.count, b.x.data(), b.y.data(), z, b.r.data());
                    break;
                case StreamFile::ContactsNpy: io::detail::put_edge_rows_npy(out, edges, new_edges); break;
            }
        }
    }

    void run() {
        for (;;) {
            std::unique_ptr<Block> b;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return !ready.empty() || closing; });
                if (ready.empty()) return;
                b = std::move(ready.front());
                ready.erase(ready.begin());
            }
            const auto t0 = std::chrono::steady_clock::now();
            try {
                write(*b);
            } catch (...) {
                std::lock_guard lock(mutex);
                error = std::current_exception();
                ready.clear();
                closing = true;
                changed.notify_all();
                return;
            }
            busy_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::lock_guard lock(mutex);
            spare.push_back(std::move(b));
            changed.notify_all();
        }
    }

    // Ends the writer once it has written what is ready (drain), or at once.
    void stop(bool drain) noexcept {
        {
            std::lock_guard lock(mutex);
            closing = true;
            if (!drain) ready.clear();
        }
        changed.notify_all();
        if (writer.joinable()) writer.join();
    }
};

PackingStream::PackingStream(OutputFolder& folder, std::span<const std::string> formats, const Container& box,
                             double eps, double neck, double rmax, std::uint64_t expected_particles)
    : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    using StreamFile = Impl::StreamFile;
    const int dimension = box.dimension;
    s.dimension = dimension;
    s.finder = std::make_unique<detail::ContactFinder>(box, eps, neck, rmax, expected_particles);
    // About 2 contacts per disc and 3 per sphere (mean coordination 4 and 6).
    const std::uint64_t expected_edges = expected_particles * (dimension == 3 ? 3 : 2);
    const std::uint64_t nodes = expected_particles + static_cast<std::uint64_t>(wall_count(dimension));
    auto open = [&](StreamFile::Kind kind, const std::string& format, const char* name, const std::string& head) {
        StreamFile f{kind, format, name, std::make_unique<io::detail::AtomicFile>(folder.file(name)), head.size()};
        f.file->append(head);
        s.files.push_back(std::move(f));
    };
    for (const std::string& format : formats) {
        if (format == "csv") {
            open(StreamFile::ParticlesCsv, format, "particles.csv", io::detail::particles_csv_header(dimension));
            open(StreamFile::ContactsMtx, format, "contacts.mtx",
                 io::detail::mtx_header(expected_particles, nodes, expected_edges, dimension));
        } else if (format == "npy") {
            open(StreamFile::ParticlesNpy, format, "particles.npy",
                 io::npy_header("<f8", expected_particles, dimension == 3 ? 5 : 4));
            open(StreamFile::ContactsNpy, format, "contacts.npy",
                 io::npy_header(io::detail::contacts_npy_descr(nodes), expected_edges, 2));
        }
    }
    s.writer = std::thread([&s] { s.run(); });
}

PackingStream::~PackingStream() { impl_->stop(false); }

void PackingStream::add(const PlacedBlock& block) {
    Impl& s = *impl_;
    if (block.first != s.particles) throw std::logic_error("PackingStream::add: blocks out of order");
    std::unique_ptr<Impl::Block> b;
    {
        std::unique_lock lock(s.mutex);
        s.changed.wait(lock, [&] { return s.ready.size() < kInFlight || s.error; });
        if (s.error) std::rethrow_exception(s.error);
        if (!s.spare.empty()) {
            b = std::move(s.spare.back());
            s.spare.pop_back();
        }
    }
    if (!b) b = std::make_unique<Impl::Block>();
    b->first = block.first;
    b->count = block.count;
    b->x.assign(block.x, block.x + block.count);
    b->y.assign(block.y, block.y + block.count);
    if (s.dimension == 3) b->z.assign(block.z, block.z + block.count);
    b->r.assign(block.r, block.r + block.count);
    s.particles += block.count;
    {
        std::lock_guard lock(s.mutex);
        s.ready.push_back(std::move(b));
    }
    s.changed.notify_all();
}

ContactGraph PackingStream::finish() {
    Impl& s = *impl_;
    s.stop(true);
    if (s.error) std::rethrow_exception(s.error);
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t particle_edges = s.finder->edges().size();
    ContactGraph graph = s.finder->finish();
    const std::vector<Edge>& all = graph.edges();
    const Edge* const walls = all.data() + particle_edges;
    const std::size_t wall_edges = all.size() - particle_edges;
    const std::size_t n = graph.discs();
    using StreamFile = Impl::StreamFile;
    for (StreamFile& f : s.files) {
        io::detail::AtomicFile& out = *f.file;
        switch (f.kind) {
            case StreamFile::ParticlesCsv: break;
            case StreamFile::ContactsMtx:
                io::detail::put_edge_rows_mtx(out, walls, wall_edges);
                out.rewrite_head(f.head, io::detail::mtx_header(n, graph.nodes(), all.size(), s.dimension));
                break;
            case StreamFile::ParticlesNpy:
                out.rewrite_head(f.head, io::npy_header("<f8", n, s.dimension == 3 ? 5 : 4));
                break;
            case StreamFile::ContactsNpy:
                io::detail::put_edge_rows_npy(out, walls, wall_edges);
                out.rewrite_head(f.head,
                                 io::npy_header(io::detail::contacts_npy_descr(graph.nodes()), all.size(), 2));
                break;
        }
    }
    for (StreamFile& f : s.files) f.file->commit();
    s.finish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return graph;
}

Packing PackingStream::take_particles(const Container& box) {
    if (impl_->writer.joinable()) throw std::logic_error("PackingStream::take_particles before finish()");
    Packing p;
    p.box = box;
    impl_->finder->take_particles(p);
    return p;
}

std::vector<std::string> PackingStream::names(std::string_view format) const {
    std::vector<std::string> out;
    for (const Impl::StreamFile& f : impl_->files)
        if (f.format == format) out.push_back(f.name);
    return out;
}

double PackingStream::contact_seconds() const noexcept { return impl_->contacts_s; }

double PackingStream::write_seconds() const noexcept { return impl_->busy_s - impl_->contacts_s + impl_->finish_s; }

}  // namespace pourpack
