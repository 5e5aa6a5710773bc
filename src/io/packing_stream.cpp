#include "pourpack/packing_stream.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "contacts/contact_finder.hpp"
#include "io/atomic_file.hpp"
#include "io/packing_rows.hpp"
#include "pourpack/npy.hpp"
#include "streaming/reachable_floor.hpp"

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
    // At finish(): the particles, the edges and the wall counts (the graph
    // and take_particles() move the finder's own out).
    bool finished = false, graph_taken = false;
    std::size_t count = 0, contact_count = 0;
    WallCounts walls{};
    std::thread writer;

    // Streaming (evict()): the writer's state, and what it publishes.
    bool evicting = false;
    double rmax = 0.0, eps = 0.0, neck = 0.0;
    std::unique_ptr<detail::ReachableFloor> reach;
    std::unique_ptr<StreamedFigures> streamed;
    PackingFigures figures;
    std::vector<double> rho;  // the window's contact radii, reused
    // Which particles are final is asked each time the window of particles
    // kept has doubled since and holds at least min_window: the flood fill
    // then costs O(1) per particle, and little, as it marks only the band
    // above the last floor, a small part of a large window.
    std::size_t min_window = 0, next_check = 0, peak = 0;
    bool evicted_any = false;
    Evictable published;  // under mutex

    // Hands the streamed figures every particle the finder holds that they
    // have not seen, in id order: all of them at the first eviction, a block
    // at a time after it (a particle stays in the finder until it is evicted,
    // and evict() catches up first).
    void catch_up_arrivals() {
        const double* const c[3] = {finder->x(), finder->y(), finder->z()};
        const double* const r = finder->r();
        for (std::size_t i = streamed->arrived(), n = finder->size(); i < n; ++i) {
            const double ci[3] = {c[0][i], c[1][i], dimension == 3 ? c[2][i] : 0.0};
            streamed->arrive(ci, r[i]);
        }
    }

    // Forgets the longest run of particles from the first kept on that no
    // later particle can reach, with the floor below everything else.
    void evict() {
        const std::size_t base = finder->kept_from(), n = finder->size();
        const int up = dimension - 1;
        const double* const c[3] = {finder->x(), finder->y(), finder->z()};
        const double* const r = finder->r();
        catch_up_arrivals();
        rho.resize(n - base);
        for (std::size_t i = base; i < n; ++i) rho[i - base] = contact_radius(r[i], neck);
        const double top_free = reach->update(n - base, c[0] + base, c[1] + base,
                                              dimension == 3 ? c[2] + base : nullptr, rho.data());
        // Every later centre lies at or above top_free: a particle whose top
        // is 2 Rmax + eps below it is beyond every later particle's reach
        // and contact test, with a rounding margin.
        const double limit = top_free - 2.0 * rmax - eps - 1e-9 * (rmax + std::abs(top_free));
        std::size_t k = base;
        for (; k < n; ++k) {
            const double ck[3] = {c[0][k], c[1][k], dimension == 3 ? c[2][k] : 0.0};
            if (!(ck[up] + r[k] < limit) || !streamed->can_finalise(ck, r[k])) break;
            streamed->finalise(ck, r[k], finder->degree()[k]);
        }
        if (k == base) return;
        double floor = top_free;
        for (std::size_t i = k; i < n; ++i) floor = std::min(floor, c[up][i]);
        if (!evicted_any) finder->drop_edges();  // written: the graph is not kept from now on
        evicted_any = true;
        finder->evict_before(k, floor);
        std::lock_guard lock(mutex);
        published = {k, floor};
    }

    // After a block: the streamed figures' arrivals, the edges written, and
    // an eviction when the window has doubled.
    void stream_block() {
        if (!evicting) {
            peak = finder->size();
            return;
        }
        // The figures see each particle once eviction has begun (before, the
        // finder holds them all, and the first eviction hands them over), and
        // the edges written are dropped.
        if (evicted_any) {
            catch_up_arrivals();
            finder->drop_edges();
        }
        const std::size_t window = finder->size() - finder->kept_from();
        peak = std::max(peak, window);
        if (window < next_check) return;
        evict();
        next_check = std::max(min_window, 2 * (finder->size() - finder->kept_from()));
    }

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
        stream_block();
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
                             double eps, double neck, double rmax, std::uint64_t expected_particles,
                             const Eviction* evict)
    : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    using StreamFile = Impl::StreamFile;
    const int dimension = box.dimension;
    s.dimension = dimension;
    // Voxels of 0.7 of the smallest contact radius: fine enough that the
    // inflated particles close every gap too narrow to pass. A base too wide
    // for a layer of them (1e12 wide) is not streamed: it holds few layers.
    const double rho_min = evict ? contact_radius(evict->rmin, neck) : 0.0;
    if (evict && !detail::ReachableFloor::fits(box, 0.7 * rho_min)) evict = nullptr;
    s.finder = std::make_unique<detail::ContactFinder>(box, eps, neck, rmax, expected_particles, !evict);
    if (evict) {
        s.evicting = true;
        s.rmax = rmax, s.eps = eps, s.neck = neck;
        if (evict->min_window < kMinStreamWindow)
            throw std::invalid_argument("PackingStream: a window below kMinStreamWindow particles");
        s.min_window = s.next_check = evict->min_window;
        s.reach = std::make_unique<detail::ReachableFloor>(box, rho_min, 0.7 * rho_min);
        s.streamed = std::make_unique<StreamedFigures>(box, evict->zone, evict->rmin, rmax);
    }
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

void PackingStream::finish() {
    Impl& s = *impl_;
    s.stop(true);
    if (s.error) std::rethrow_exception(s.error);
    const auto t0 = std::chrono::steady_clock::now();
    detail::ContactFinder& finder = *s.finder;
    const std::vector<Edge> walls = finder.wall_edges();
    const std::size_t n = finder.size();
    const std::size_t nodes = n + static_cast<std::size_t>(wall_count(s.dimension));
    const std::size_t edges = finder.edge_count() + walls.size();
    s.count = n, s.contact_count = edges, s.walls = finder.wall_counts();
    using StreamFile = Impl::StreamFile;
    for (StreamFile& f : s.files) {
        io::detail::AtomicFile& out = *f.file;
        switch (f.kind) {
            case StreamFile::ParticlesCsv: break;
            case StreamFile::ContactsMtx:
                io::detail::put_edge_rows_mtx(out, walls.data(), walls.size());
                out.rewrite_head(f.head, io::detail::mtx_header(n, nodes, edges, s.dimension));
                break;
            case StreamFile::ParticlesNpy:
                out.rewrite_head(f.head, io::npy_header("<f8", n, s.dimension == 3 ? 5 : 4));
                break;
            case StreamFile::ContactsNpy:
                io::detail::put_edge_rows_npy(out, walls.data(), walls.size());
                out.rewrite_head(f.head, io::npy_header(io::detail::contacts_npy_descr(nodes), edges, 2));
                break;
        }
    }
    if (s.evicted_any) {
        const std::size_t k = finder.kept_from();
        s.figures = s.streamed->finish(n - k, finder.x() + k, finder.y() + k, s.dimension == 3 ? finder.z() + k : nullptr,
                                       finder.r() + k, finder.degree() + k, edges, finder.wall_counts());
    }
    for (StreamFile& f : s.files) f.file->commit();
    s.finished = true;
    s.finish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ContactGraph PackingStream::graph() {
    if (!impl_->finished || impl_->evicted_any || impl_->graph_taken)
        throw std::logic_error("PackingStream::graph before finish(), after eviction or twice");
    impl_->graph_taken = true;
    return impl_->finder->finish();
}

std::span<const std::uint32_t> PackingStream::coordination() const {
    if (!impl_->finished || impl_->evicted_any)
        throw std::logic_error("PackingStream::coordination before finish() or after eviction");
    return {impl_->finder->degree(), impl_->count};
}

std::size_t PackingStream::contact_count() const noexcept { return impl_->contact_count; }

WallCounts PackingStream::wall_counts() const noexcept { return impl_->walls; }

Evictable PackingStream::evictable() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->published;
}

bool PackingStream::evicted() const noexcept { return impl_->evicted_any; }

const PackingFigures& PackingStream::figures() const {
    if (!impl_->evicted_any) throw std::logic_error("PackingStream::figures without eviction");
    return impl_->figures;
}

std::size_t PackingStream::peak_window() const noexcept { return impl_->peak; }

Packing PackingStream::take_particles(const Container& box) {
    if (impl_->writer.joinable()) throw std::logic_error("PackingStream::take_particles before finish()");
    if (impl_->evicted_any) throw std::logic_error("PackingStream::take_particles after eviction");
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
