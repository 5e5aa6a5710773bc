// The one folder loader (folder.hpp): every command reads packings through it.

#include "pourpack/folder.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "pourpack/error.hpp"
#include "pourpack/foreign.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"
#include "io/number_text.hpp"

namespace fs = std::filesystem;

namespace pourpack {

namespace {

/// The height of a box without a lid (Container::has_lid).
constexpr double kNoLid = std::numeric_limits<double>::infinity();

using detail::text_17g;

/// A number of the summary: present, a number, finite; InputError otherwise.
double number_at(const nlohmann::json& obj, const char* key, const std::string& name) {
    const auto it = obj.find(key);
    if (it == obj.end()) throw InputError(name + ": '" + key + "' is missing");
    if (!it->is_number()) throw InputError(name + ": '" + key + "' is not a number: " + it->dump());
    const double v = it->get<double>();
    if (!std::isfinite(v)) throw InputError(name + ": '" + key + "' is not finite, got " + text_17g(v));
    return v;
}

double optional_number(const nlohmann::json& obj, const char* key, double fallback, const std::string& name) {
    if (!obj.contains(key) || obj.at(key).is_null()) return fallback;
    return number_at(obj, key, name);
}

}  // namespace

void check_box(const Container& box, const std::string& where, bool open_top_allowed) {
    if (box.dimension != 2 && box.dimension != 3)
        throw InputError(where + ": dimension must be 2 or 3, got " + std::to_string(box.dimension));
    auto side = [&](const char* name, double v) {
        if (!std::isfinite(v) || !(v > 0.0))
            throw InputError(where + ": " + name + " must be a finite positive number, got " + text_17g(v));
    };
    side("width", box.width);
    if (box.dimension == 3) side("depth", box.depth);
    if (box.has_lid() || !open_top_allowed || std::isnan(box.height)) side("height", box.height);
    double measure = box.width * (box.dimension == 3 ? box.depth : 1.0);
    if (box.has_lid()) measure *= box.height;
    if (!std::isfinite(measure))
        throw InputError(where + ": the box " + text_17g(box.width) + (box.dimension == 3 ? " x " + text_17g(box.depth) : "") +
                         (box.has_lid() ? " x " + text_17g(box.height) : "") + " is too large (its " +
                         (box.dimension == 3 ? "volume" : "area") + " overflows)");
}

FolderSummary parse_summary(std::string_view text, const std::string& name) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        throw InputError(name + ": " + e.what());
    }
    if (!doc.is_object()) throw InputError(name + ": not a JSON object");
    const auto par_it = doc.find("parameters");
    if (par_it == doc.end() || !par_it->is_object()) throw InputError(name + ": no \"parameters\" object");
    const nlohmann::json& par = *par_it;
    FolderSummary s;
    s.present = true;
    const double dim = optional_number(doc, "dimension", 2.0, name);
    if (dim != 2.0 && dim != 3.0) throw InputError(name + ": dimension must be 2 or 3, got " + text_17g(dim));
    s.box.dimension = static_cast<int>(dim);
    s.box.width = number_at(par, "width", name);
    if (s.box.dimension == 3) s.box.depth = number_at(par, "depth", name);
    s.box.height = par.contains("height") && par.at("height").is_null() ? kNoLid : number_at(par, "height", name);
    if (par.contains("periodic")) {
        if (!par.at("periodic").is_boolean())
            throw InputError(name + ": 'periodic' is not true or false: " + par.at("periodic").dump());
        s.box.periodic = par.at("periodic").get<bool>();
    }
    if (par.contains("container")) {
        const nlohmann::json& c = par.at("container");
        if (!c.is_string() || (c != "box" && c != "cylinder"))
            throw InputError(name + ": 'container' is not \"box\" or \"cylinder\": " + c.dump());
        if (c == "cylinder") {
            if (s.box.dimension != 3) throw InputError(name + ": a cylindrical container needs dimension 3");
            if (s.box.periodic) throw InputError(name + ": a cylindrical container cannot be periodic");
            s.box.cylinder = true;
            s.box.cyl_radius = number_at(par, "cyl_radius", name);
            if (!(std::isfinite(s.box.cyl_radius) && s.box.cyl_radius > 0.0))
                throw InputError(name + ": cyl_radius must be a finite positive number, got " + text_17g(s.box.cyl_radius));
            if (s.box.width != 2.0 * s.box.cyl_radius || s.box.depth != 2.0 * s.box.cyl_radius)
                throw InputError(name + ": a cylinder of cyl_radius " + text_17g(s.box.cyl_radius) +
                                 " has width and depth " + text_17g(2.0 * s.box.cyl_radius) + ", got " +
                                 text_17g(s.box.width) + " and " + text_17g(s.box.depth));
        }
    }
    check_box(s.box, name);
    s.eps = optional_number(par, "eps", 0.0, name);
    if (s.eps < 0.0) throw InputError(name + ": eps must be >= 0, got " + text_17g(s.eps));
    s.neck = optional_number(par, "neck", 0.0, name);
    if (s.neck < 0.0) throw InputError(name + ": neck must be >= 0, got " + text_17g(s.neck));
    s.rolling_angle = optional_number(par, "rolling_angle", 0.0, name);
    if (!(s.rolling_angle >= 0.0 && s.rolling_angle < 90.0))
        throw InputError(name + ": rolling_angle must be >= 0 and below 90, got " + text_17g(s.rolling_angle));
    s.zone = optional_number(par, "zone", 4.0, name);
    if (s.zone < 0.0 || s.zone > 1e6) throw InputError(name + ": zone must be in [0, 1e6], got " + text_17g(s.zone));
    // Radii and the particle count, when the summary gives them: the loader
    // checks them against the particles (load_folder).
    s.rmin = optional_number(par, "rmin", 0.0, name);
    s.rmax = optional_number(par, "rmax", 0.0, name);
    if (par.contains("rmin") && !(s.rmin > 0.0)) throw InputError(name + ": rmin must be > 0, got " + text_17g(s.rmin));
    if (par.contains("rmax") && !(s.rmax >= s.rmin && s.rmax > 0.0))
        throw InputError(name + ": rmax must be > 0 and >= rmin, got " + text_17g(s.rmax));
    if (doc.contains("n")) {
        const double n = number_at(doc, "n", name);
        if (!(n >= 0.0 && n <= 9.007199254740992e15 && n == std::floor(n)))
            throw InputError(name + ": n must be a particle count, got " + doc.at("n").dump());
        s.n = static_cast<std::uint64_t>(n);
        s.has_n = true;
    }
    s.json = std::string(text);
    return s;
}

namespace {

std::string box_text(const Container& box) {
    return text_17g(box.width) + (box.dimension == 3 ? " x " + text_17g(box.depth) : std::string()) + " x " +
           (box.has_lid() ? text_17g(box.height) : std::string("open top"));
}

/// What every loaded packing goes through once its particles and box are
/// known: the particles checked against the box, eps and neck settled, and
/// the contacts read from `contact_dir`'s file (when not empty) or found from
/// the geometry.
void finish(LoadedFolder& out, const FolderLoadOptions& options, const fs::path* contact_dir) {
    std::error_code ec;
    const Packing& p = out.packing;
    const Container& box = p.box;
    const int up = box.dimension - 1;
    for (std::size_t i = 0; i < p.size(); ++i) {
        // The readers refuse non-finite values and radii <= 0; a particle
        // that does not even reach into the box means the box is wrong.
        double c[3];
        p.centre(i, c);
        const double r = p.r[i];
        // The particle as the messages name it (formatted only for one).
        auto particle = [&] {
            std::string at = "(";
            at += text_17g(c[0]);
            for (int a = 1; a <= up; ++a) at += ", " + text_17g(c[a]);
            const std::uint64_t id = out.ids.empty() ? i + 1 : out.ids[i];
            return out.particles_file + ": particle " + std::to_string(id) + " at " + at + ") of radius " + text_17g(r);
        };
        for (int a = 0; a <= up; ++a)
            if (!std::isfinite(c[a] + r) || !std::isfinite(c[a] - r))
                throw InputError(particle() + " reaches beyond the largest number");
        bool outside = false;
        for (int a = 0; a <= up; ++a)
            outside = outside || c[a] + r < 0.0 || ((a < up || box.has_lid()) && c[a] - r > box.extent(a));
        if (outside)
            throw InputError(particle() + " lies wholly outside the box " + box_text(box) +
                             (out.foreign ? " (" + out.box_source + ")" : std::string()));
    }

    out.eps = options.eps ? *options.eps
              : out.summary.present ? out.summary.eps
                                    : 1e-6 * p.min_radius();
    out.neck = options.neck ? *options.neck : out.summary.neck;
    if (!std::isfinite(out.eps) || out.eps < 0.0) throw InputError("eps must be a finite number >= 0, got " + text_17g(out.eps));
    if (!std::isfinite(out.neck) || out.neck < 0.0 || (p.size() && out.neck >= p.min_radius()))
        throw InputError("neck must be >= 0 and below the smallest radius " + text_17g(p.min_radius()) + ", got " +
                         text_17g(out.neck));

    if (contact_dir != nullptr && !options.contacts_from_geometry) {
        const fs::path mtx = *contact_dir / "contacts.mtx", cnpy = *contact_dir / "contacts.npy";
        if (fs::exists(mtx, ec)) {
            out.graph = io::read_contacts_mtx(mtx.string(), box.dimension);
            out.contacts_file = mtx.string();
        } else if (fs::exists(cnpy, ec)) {
            out.graph = io::read_contacts_npy(cnpy.string(), p.size(), box.dimension);
            out.contacts_file = cnpy.string();
        }
    }
    if (!out.contacts_file.empty()) {
        out.contacts_from_file = true;
        if (out.graph.discs() != p.size())
            throw InputError(out.contacts_file + " has " + std::to_string(out.graph.discs()) +
                             " particle nodes, " + out.particles_file + " " + std::to_string(p.size()) + " particles");
        if (out.graph.dimension() != box.dimension)
            throw InputError(out.contacts_file + " is a " + std::to_string(out.graph.dimension()) +
                             "D matrix, the packing is " + std::to_string(box.dimension) + "D");
    } else {
        out.graph = ContactGraph::build(p, out.eps, out.neck);
    }
}

const char* noun_of(int dimension) { return dimension == 3 ? "spheres (3D)" : "discs (2D)"; }

}  // namespace

LoadedFolder load_folder(const std::string& dir_name, const FolderLoadOptions& options) {
    const fs::path dir(dir_name);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError("'" + dir_name + "' is not a folder");
    LoadedFolder out;
    const fs::path summary = dir / "summary.json";
    if (fs::exists(summary, ec)) {
        out.summary = parse_summary(io::read_text_file(summary.string()), summary.string());
        out.packing.box = out.summary.box;
        out.box_source = "summary.json";
    } else if (!options.width) {
        throw InputError("'" + dir_name +
                         "' has no summary.json: an incomplete run (generate writes it last), or a packing from "
                         "elsewhere (then give the box with --width and --height)");
    } else {
        out.foreign = true;
        out.box_source = "--width/--height";
        out.packing.box.height = kNoLid;  // no lid unless given
        if (options.depth) out.packing.box.dimension = 3;
    }
    if (options.width) out.packing.box.width = *options.width;
    if (options.height) out.packing.box.height = *options.height;
    if (options.depth) out.packing.box.depth = *options.depth;
    check_box(out.packing.box, "'" + dir_name + "'");
    const int dimension = out.packing.box.dimension;  // the readers set the particles' own

    const fs::path csv = dir / "particles.csv", npy = dir / "particles.npy";
    if (fs::exists(csv, ec)) {
        io::read_particles_csv(csv.string(), out.packing);
        out.particles_file = csv.string();
    } else if (fs::exists(npy, ec)) {
        io::read_particles_npy(npy.string(), out.packing);
        out.particles_file = npy.string();
        out.format = "npy";
    } else {
        throw InputError("'" + dir_name + "' has neither particles.csv nor particles.npy");
    }
    if (out.packing.box.dimension != dimension) {
        if (out.summary.present || options.depth || out.packing.box.dimension == 2)
            throw InputError(out.particles_file + " holds " + noun_of(out.packing.box.dimension) + " but " +
                             (out.summary.present ? "summary.json says" : "the options say") + " dimension " +
                             std::to_string(dimension));
        throw InputError(out.particles_file + " holds spheres (3D): give the box's depth with --depth");
    }
    if (options.dimension && *options.dimension != out.packing.box.dimension)
        throw InputError(out.particles_file + " holds " + noun_of(out.packing.box.dimension) + ", --dim " +
                         std::to_string(*options.dimension) + " asked for");
    const Packing& p = out.packing;
    if (out.summary.has_n && out.summary.n != p.size())
        throw InputError(out.particles_file + " holds " + std::to_string(p.size()) + " particles, summary.json says n = " +
                         std::to_string(out.summary.n));
    if (out.summary.rmax > 0.0 && p.size() &&
        (p.max_radius() > out.summary.rmax * (1 + 1e-12) || p.min_radius() < out.summary.rmin * (1 - 1e-12)))
        throw InputError(out.particles_file + ": radii " + text_17g(p.min_radius()) + ".." + text_17g(p.max_radius()) +
                         " outside summary.json's rmin..rmax " + text_17g(out.summary.rmin) + ".." + text_17g(out.summary.rmax));
    finish(out, options, &dir);
    return out;
}

LoadedFolder load_packing(const std::string& path, const FolderLoadOptions& options) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return load_folder(path, options);
    if (!fs::exists(path, ec)) throw InputError("'" + path + "' is neither a folder nor a file");
    if (options.dimension && *options.dimension != 2 && *options.dimension != 3)
        throw InputError("--dim must be 2 or 3, got " + std::to_string(*options.dimension));
    const io::ParticleFileFormat format = io::particle_file_format(path);
    LoadedFolder out;
    out.foreign = true;
    out.particles_file = path;
    out.format = io::format_name(format);
    io::ForeignParticles file;
    io::ForeignReadOptions read;
    read.dimension = options.dimension;
    read.frame = options.frame;
    if (options.frame != 1 && (format == io::ParticleFileFormat::Csv || format == io::ParticleFileFormat::Npy))
        throw InputError("--frame " + std::to_string(options.frame) + ": '" + path + "' is a " + out.format +
                         " file, which holds one frame");
    switch (format) {
        case io::ParticleFileFormat::Csv: io::read_particles_csv(path, file.packing); break;
        case io::ParticleFileFormat::Npy: io::read_particles_npy(path, file.packing); break;
        case io::ParticleFileFormat::ExtXyz: file = io::read_extxyz(path, read); break;
        case io::ParticleFileFormat::LammpsDump: file = io::read_lammps_dump(path, read); break;
    }
    const int dim = file.packing.box.dimension;
    if (options.dimension && *options.dimension != dim)
        throw InputError(path + " holds " + noun_of(dim) + ", --dim " + std::to_string(*options.dimension) + " asked for");
    out.packing = std::move(file.packing);
    out.ids = std::move(file.ids);

    // The box: each side the options give, the rest from the file.
    Container box;
    box.dimension = dim;
    const bool given = options.width || options.height || options.depth;
    if (file.box) {
        box = *file.box;
        out.box_source = given ? file.box_source + " and the options" : file.box_source;
    } else {
        if (!options.width || (dim == 3 && !options.depth)) {
            const std::string need = dim == 3 ? "--width, --depth and --height" : "--width and --height";
            throw InputError(path + (file.box_problem.empty() ? std::string(" gives no box") : ": " + file.box_problem) +
                             ": give the box with " + need);
        }
        box.height = kNoLid;  // no lid unless given
        out.box_source = "the options";
    }
    if (options.depth && dim == 2) throw InputError("--depth: '" + path + "' holds discs (2D), which have no depth");
    if (options.width) box.width = *options.width;
    if (options.height) box.height = *options.height;
    if (options.depth) box.depth = *options.depth;
    check_box(box, "'" + path + "'");
    out.packing.box = box;
    // A periodic box holds its centres in [0, L) (a dump may write them just
    // outside, or unwrapped).
    for (int a = 0; a < dim; ++a) {
        if (!box.wraps(a)) continue;
        const double L = box.extent(a);
        std::vector<double>& c = a == 0 ? out.packing.x : out.packing.y;
        for (double& v : c) {
            if (v >= 0.0 && v < L) continue;
            v -= L * std::floor(v / L);
            if (!(v >= 0.0 && v < L)) v = 0.0;  // rounding up to L
        }
    }
    finish(out, options, nullptr);
    return out;
}

}  // namespace pourpack
