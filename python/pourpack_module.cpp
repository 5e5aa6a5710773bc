// The compiled part of the Python module `pourpack` (python/pourpack/__init__.py
// is the user-facing part): the library's classes and functions as they are,
// results as plain Python objects and numpy arrays. Every long computation
// runs with the GIL released; pourpack::InputError becomes ValueError with
// the library's message (the command line's, since both share the checks).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/analysis_json.hpp"
#include "pourpack/analysis_options.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/ensemble_folders.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/generate_options.hpp"
#include "pourpack/output_folder.hpp"
#include "pourpack/packing_writer.hpp"
#include "pourpack/percolation.hpp"
#include "pourpack/percolation_run.hpp"
#include "pourpack/validate.hpp"
#include "pourpack/version.hpp"
#include "pourpack/voronoi.hpp"

namespace py = pybind11;
using namespace pourpack;

namespace {

/// A packing with its contact graph and its summary: generated (the
/// deposition is kept, and the arrays are views on its storage) or loaded.
struct PyPacking {
    std::shared_ptr<const Deposition> deposition;  // generated
    Packing loaded;                                // loaded
    ContactGraph graph;
    std::string summary;  // summary.json's object (text)
    double eps = 0.0, neck = 0.0;
    std::string source = "the generated packing";  // as messages name it: the folder of a loaded one

    const Packing& packing() const noexcept { return deposition ? deposition->packing() : loaded; }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A read-only numpy view of `data` (n rows, `cols` columns if > 0) whose
/// base is `owner`, so the storage lives as long as the array.
template <class T>
py::array view(const T* data, std::size_t n, std::size_t cols, py::handle owner) {
    static const T empty{};
    const T* ptr = data ? data : &empty;
    py::array a = cols == 0 ? py::array_t<T>({n}, {sizeof(T)}, ptr, owner)
                            : py::array_t<T>({n, cols}, {cols * sizeof(T), sizeof(T)}, ptr, owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

py::object coordinate(py::object self, int axis) {
    const Packing& p = self.cast<const PyPacking&>().packing();
    if (axis == 2 && p.dimension() != 3) return py::none();
    const std::vector<double>& v = axis == 3 ? p.r : p.coord(axis);
    return view(v.data(), v.size(), 0, self);
}

/// Disc-disc contacts come first in the graph (sorted by row, walls are the
/// highest rows): the first k edges.
std::size_t disc_contacts(const ContactGraph& g) {
    std::size_t k = 0;
    while (k < g.edges().size() && g.edges()[k].row < g.discs()) ++k;
    return k;
}

PyPacking generate(const GenerateOptions& args) {
    DepositionOptions options = make_deposition_options(args);
    const double eps = contact_eps(args, options.radii);
    const double zone = boundary_zone(args);
    PyPacking out;
    {
        py::gil_scoped_release release;
        const auto t0 = std::chrono::steady_clock::now();
        auto deposition = std::make_shared<Deposition>(options);
        deposition->compute();
        const double deposition_s = seconds_since(t0);
        const auto t1 = std::chrono::steady_clock::now();
        out.graph = ContactGraph::build(deposition->packing(), eps, options.neck);
        const double contacts_s = seconds_since(t1);
        const bool dense = packing_files(args, out.graph.nodes()).dense;
        nlohmann::json s = nlohmann::json::parse(packing_summary(
            deposition->packing(), out.graph, packing_run(*deposition, args.radii, eps, zone), dense));
        s["timings"] = {{"deposition_s", deposition_s}, {"contacts_s", contacts_s}};
        out.summary = s.dump();
        out.deposition = std::move(deposition);
    }
    out.eps = eps;
    out.neck = options.neck;
    return out;
}

PyPacking load(const std::string& dir, std::optional<double> width, std::optional<double> height,
               std::optional<double> eps) {
    FolderLoadOptions options;
    options.width = width;
    options.height = height;
    options.eps = eps;
    PyPacking out;
    {
        py::gil_scoped_release release;
        LoadedFolder f = load_folder(dir, options);
        out.loaded = std::move(f.packing);
        out.graph = std::move(f.graph);
        out.summary = f.summary.present ? f.summary.json : "{}";
        out.eps = f.eps;
        out.neck = f.neck;
    }
    out.source = dir;
    return out;
}

/// Writes the folder as `pourpack generate` does; dense: -1 by size, 0 never,
/// 1 always. Returns the summary written, which becomes the packing's.
std::string save(PyPacking& p, const std::string& dir, const std::string& format, int dense) {
    PackingFiles files;
    files.formats = format_list(format);
    files.dense = dense < 0 ? dense_by_default(p.graph) : dense > 0;
    if (p.deposition && !p.deposition->options().trace.empty()) files.traces = &p.deposition->traces();
    nlohmann::json s = nlohmann::json::parse(p.summary);
    if (s.contains("parameters") && s["parameters"].is_object()) s["parameters"]["dense"] = files.dense;
    std::string written;
    {
        py::gil_scoped_release release;
        OutputFolder folder(dir, "save");
        written = write_packing_folder(folder, p.packing(), p.graph, s.dump(), files);
        folder.keep();
    }
    p.summary = written;
    return written;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
    return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

/// A summary's parameters.NAME, else `otherwise`.
double parameter(const std::string& summary, const char* name, double otherwise) {
    const nlohmann::json s = nlohmann::json::parse(summary);
    return s.contains("parameters") && s["parameters"].is_object() ? s["parameters"].value(name, otherwise) : otherwise;
}

/// `pourpack analyze`: analysis.json's text (pourpack/analysis_json.hpp).
std::string analyze(const PyPacking& p, const AnalyzeOptions& texts) {
    make_analysis_options(texts);  // checked before anything else
    if (p.packing().size() == 0) throw InputError("the packing holds no discs");
    // As `pourpack analyze`: the run's zone, else 4.
    PackingAnalysis analysis(make_analysis_options(texts, parameter(p.summary, "zone", 4.0)));
    {
        py::gil_scoped_release release;
        analysis.compute(p.packing(), p.graph);
    }
    return analysis_json(analysis.result());
}

py::dict validate_packing(const PyPacking& p) {
    ValidationOptions options;
    options.eps = p.eps;
    options.neck = p.neck;
    // As `pourpack validate`: the radii against the summary's distribution
    // (exactly when the seed and the attempts are known), gravity but for rsa.
    const SummaryChecks from_summary = summary_checks(p.summary);
    from_summary.apply(options);
    ValidationReport report;
    {
        py::gil_scoped_release release;
        report = validate(p.packing(), p.graph, options);
    }
    py::dict checks;
    for (const auto& c : report.checks) {
        py::dict d;
        d["failures"] = c.failures;
        d["examples"] = c.examples;
        checks[py::str(c.name)] = d;
    }
    py::dict out;
    out["ok"] = report.ok();
    out["radii_checked"] = from_summary.radii.has_value();
    out["checks"] = checks;
    return out;
}

/// `pourpack percolate` on a packing (pourpack/percolation_run.hpp):
/// percolation.json's text, and the canonical curve as arrays (percolation.csv).
py::tuple percolate(const PyPacking& p, const PercolateOptions& texts, std::int64_t threads) {
    PercolateSettings settings = check_percolate_options(texts);
    PercolationJob job;
    job.threads = checked_threads(threads);  // the results do not depend on it
    settings.percolation.directions = resolve_directions(settings.directions, p.graph.dimension(), p.source);
    const double rmax = parameter(p.summary, "rmax", 0.0);  // as the program: the run's, else the largest radius
    std::optional<PercolationRun> run;
    {
        py::gil_scoped_release release;
        run.emplace(run_percolation(p.graph, &p.packing(), rmax, settings, job));
    }
    py::dict curve;
    const PercolationCurve& c = run->percolation.curve();
    curve["p"] = array_of(c.p);
    for (SpanDirection d : settings.percolation.directions)
        curve[py::str(std::string("R_") + direction_name(d))] = array_of(c.spanning[static_cast<std::size_t>(d)]);
    curve["P_inf"] = array_of(c.largest);
    curve["S"] = array_of(c.mean_finite);
    return py::make_tuple(percolation_json(*run), curve);
}

/// `pourpack voronoi` on a packing (pourpack/voronoi.hpp): voronoi.json's
/// text, the per-particle columns of voronoi.csv and the neighbour lists as
/// arrays, and with `cells` the cells' faces and vertices (VoronoiCells).
py::tuple voronoi(const PyPacking& p, const AnalyzeOptions& texts, bool cells) {
    make_analysis_options(texts);  // checked before anything else, as the program does
    if (p.packing().size() == 0) throw InputError("'" + p.source + "' holds no particles");
    VoronoiOptions options;
    options.zone = make_analysis_options(texts, parameter(p.summary, "zone", 4.0)).zone;
    options.keep_cells = cells;
    VoronoiTessellation tessellation(options);
    {
        py::gil_scoped_release release;
        tessellation.compute(p.packing(), p.graph);
    }
    const VoronoiResult& r = tessellation.result();
    py::dict particles;
    particles["measure"] = array_of(r.measure);
    particles["local_packing_fraction"] = array_of(r.local_packing_fraction);
    particles["neighbours"] = array_of(r.neighbours);
    particles["contacts"] = array_of(r.contacts);
    particles["contacts_shared"] = array_of(r.contacts_shared);
    py::array_t<bool> interior(static_cast<py::ssize_t>(r.interior.size()));
    for (std::size_t i = 0; i < r.interior.size(); ++i) interior.mutable_at(static_cast<py::ssize_t>(i)) = r.interior[i] != 0;
    particles["interior"] = interior;
    particles["neighbour_offsets"] = array_of(r.neighbour_offsets);
    particles["neighbour_ids"] = array_of(r.neighbour_ids);
    py::object geometry = py::none();
    if (cells) {
        py::dict c;
        c["cell_faces"] = array_of(r.cells.cell_faces);
        c["face_neighbour"] = array_of(r.cells.face_neighbour);
        c["face_extent"] = array_of(r.cells.face_extent);
        c["face_vertices"] = array_of(r.cells.face_vertices);
        const auto dim = static_cast<std::size_t>(r.dimension);
        py::array_t<double> vertices({r.cells.vertices.size() / dim, dim});
        std::copy(r.cells.vertices.begin(), r.cells.vertices.end(), vertices.mutable_data());
        c["vertices"] = vertices;
        geometry = c;
    }
    return py::make_tuple(voronoi_json(r), particles, geometry);
}

/// `pourpack ensemble`: ensemble.json's figures as text
/// (pourpack/analysis_json.hpp) and the columns of runs.csv as arrays; with
/// `keep`, each run's packing folder in it (`ensemble --keep`).
py::tuple ensemble(const GenerateOptions& args, std::int64_t runs, std::int64_t threads,
                   const std::optional<std::string>& keep) {
    EnsembleOptions options = make_ensemble_options(args, runs, threads);
    std::optional<OutputFolder> folder;
    if (keep) {
        folder.emplace(*keep, "keep");
        keep_run_folders(options, args, *keep);
    }
    Ensemble e(options);
    {
        py::gil_scoped_release release;
        e.compute();
    }
    if (folder) folder->keep();
    // runs.csv: run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union
    std::vector<std::uint64_t> run, seed, n, fmin, fmax;
    std::vector<double> pf, pfi, fm, pfu;
    for (const RunRecord& r : e.runs()) {
        run.push_back(r.run + 1);
        seed.push_back(r.seed);
        n.push_back(r.analysis.n);
        pf.push_back(r.analysis.packing_fraction);
        pfi.push_back(r.analysis.packing_fraction_interior);
        fm.push_back(r.analysis.coordination.mean);
        fmin.push_back(r.analysis.coordination.min);
        fmax.push_back(r.analysis.coordination.max);
        pfu.push_back(r.analysis.packing_fraction_union);
    }
    py::dict per_run;
    per_run["run"] = array_of(run);
    per_run["seed"] = array_of(seed);
    per_run["n"] = array_of(n);
    per_run["packing_fraction"] = array_of(pf);
    per_run["packing_fraction_interior"] = array_of(pfi);
    per_run["f_mean"] = array_of(fm);
    per_run["f_min"] = array_of(fmin);
    per_run["f_max"] = array_of(fmax);
    per_run["packing_fraction_union"] = array_of(pfu);
    return py::make_tuple(ensemble_results_json(e), per_run);
}

}  // namespace

PYBIND11_MODULE(_pourpack, m) {
    m.doc() = "pourpack: dense random packings of discs and spheres by exact pouring (compiled part)";
    m.attr("__version__") = version;
    py::register_exception_translator([](std::exception_ptr e) {
        try {
            if (e) std::rethrow_exception(e);
        } catch (const InputError& err) {
            PyErr_SetString(PyExc_ValueError, err.what());
        }
    });

    py::class_<DistributionSpec>(m, "DistributionSpec")
        .def(py::init<>())
        .def_readwrite("radius", &DistributionSpec::radius)
        .def_readwrite("mixture", &DistributionSpec::mixture)
        .def_readwrite("by", &DistributionSpec::by)
        .def_readwrite("normal", &DistributionSpec::normal)
        .def_readwrite("lognormal", &DistributionSpec::lognormal)
        .def_readwrite("sieve", &DistributionSpec::sieve);

    py::class_<GenerateOptions>(m, "GenerateOptions", "the generate options as the command line's texts")
        .def(py::init<>())
        .def_readwrite("dim", &GenerateOptions::dim)
        .def_readwrite("width", &GenerateOptions::width)
        .def_readwrite("depth", &GenerateOptions::depth)
        .def_readwrite("height", &GenerateOptions::height)
        .def_readwrite("periodic", &GenerateOptions::periodic)
        .def_readwrite("container", &GenerateOptions::container)
        .def_readwrite("cyl_radius", &GenerateOptions::cyl_radius)
        .def_readwrite("radii", &GenerateOptions::radii)
        .def_readwrite("seed", &GenerateOptions::seed)
        .def_readwrite("eps", &GenerateOptions::eps)
        .def_readwrite("max_failures", &GenerateOptions::max_failures)
        .def_readwrite("count", &GenerateOptions::count)
        .def_readwrite("method", &GenerateOptions::method)
        .def_readwrite("dy", &GenerateOptions::dy)
        .def_readwrite("neck", &GenerateOptions::neck)
        .def_readwrite("rolling_angle", &GenerateOptions::rolling_angle)
        .def_readwrite("target_eta", &GenerateOptions::target_eta)
        .def_readwrite("calibration", &GenerateOptions::calibration)
        .def_readwrite("trace", &GenerateOptions::trace)
        .def_readwrite("zone_text", &GenerateOptions::zone_text)
        .def_readwrite("format", &GenerateOptions::format)
        .def_readwrite("dense", &GenerateOptions::dense)
        .def_readwrite("no_dense", &GenerateOptions::no_dense)
        .def_readwrite("target_fraction", &GenerateOptions::target_fraction);

    py::class_<AnalyzeOptions>(m, "AnalyzeOptions", "the analyze options as the command line's texts")
        .def(py::init<>())
        .def_readwrite("zone", &AnalyzeOptions::zone)
        .def_readwrite("profile_bin", &AnalyzeOptions::profile_bin)
        .def_readwrite("radial_bin", &AnalyzeOptions::radial_bin);

    py::class_<PercolateOptions>(m, "PercolateOptions", "the percolate options as the command line's texts")
        .def(py::init<>())
        .def_readwrite("mode", &PercolateOptions::mode)
        .def_readwrite("runs", &PercolateOptions::runs)
        .def_readwrite("seed", &PercolateOptions::seed)
        .def_readwrite("direction", &PercolateOptions::direction)
        .def_readwrite("top_zone", &PercolateOptions::top_zone)
        .def_readwrite("conducting", &PercolateOptions::conducting)
        .def_readwrite("at", &PercolateOptions::at)
        .def_readwrite("points", &PercolateOptions::points);

    py::class_<PyPacking>(m, "PackingData", "a packing, its contacts and its summary")
        .def_property_readonly("n", [](const PyPacking& p) { return p.packing().size(); })
        .def_property_readonly("dimension", [](const PyPacking& p) { return p.packing().dimension(); })
        .def_property_readonly("x", [](py::object self) { return coordinate(self, 0); })
        .def_property_readonly("y", [](py::object self) { return coordinate(self, 1); })
        .def_property_readonly("z", [](py::object self) { return coordinate(self, 2); })
        .def_property_readonly("r", [](py::object self) { return coordinate(self, 3); })
        .def_property_readonly("box",
                               [](const PyPacking& p) {
                                   const Container& b = p.packing().box;
                                   py::dict d;
                                   d["dimension"] = b.dimension;
                                   d["width"] = b.width;
                                   if (b.dimension == 3) d["depth"] = b.depth;
                                   d["height"] = b.has_lid() ? py::object(py::float_(b.height)) : py::object(py::none());
                                   d["periodic"] = b.periodic;
                                   if (b.cylinder) d["container"] = "cylinder", d["cyl_radius"] = b.cyl_radius;
                                   return d;
                               })
        .def_property_readonly("contacts",
                               [](py::object self) {
                                   const ContactGraph& g = self.cast<const PyPacking&>().graph;
                                   const std::size_t k = disc_contacts(g);
                                   static_assert(sizeof(Edge) == 2 * sizeof(std::uint32_t));
                                   return view(k ? &g.edges()[0].row : nullptr, k, 2, self);
                               })
        .def_property_readonly("wall_contacts",
                               [](const PyPacking& p) {
                                   const ContactGraph& g = p.graph;
                                   const std::size_t k = disc_contacts(g);
                                   py::array_t<std::int64_t> a({g.edges().size() - k, std::size_t{2}});
                                   auto w = a.mutable_unchecked<2>();
                                   for (std::size_t i = k; i < g.edges().size(); ++i) {
                                       w(static_cast<py::ssize_t>(i - k), 0) = g.edges()[i].col;
                                       w(static_cast<py::ssize_t>(i - k), 1) =
                                           g.edges()[i].row - static_cast<std::int64_t>(g.discs());
                                   }
                                   return a;
                               })
        .def_property_readonly("walls",
                               [](const PyPacking& p) {
                                   py::list names;
                                   for (const Wall w : walls_of(p.packing().dimension())) names.append(wall_name(w));
                                   return names;
                               })
        .def_property_readonly("coordination",
                               [](const PyPacking& p) { return array_of(p.graph.coordination()); })
        .def_readonly("eps", &PyPacking::eps)
        .def_readonly("neck", &PyPacking::neck)
        .def_property_readonly("summary_json", [](const PyPacking& p) { return p.summary; })
        .def("save", &save, py::arg("folder"), py::arg("format"), py::arg("dense"));

    m.def("generate", &generate, py::arg("options"));
    m.def("load", &load, py::arg("folder"), py::arg("width") = py::none(), py::arg("height") = py::none(),
          py::arg("eps") = py::none());
    m.def("analyze", &analyze, py::arg("packing"), py::arg("options"));
    m.def("validate", &validate_packing, py::arg("packing"));
    m.def("percolate", &percolate, py::arg("packing"), py::arg("options"), py::arg("threads") = 1);
    m.def("voronoi", &voronoi, py::arg("packing"), py::arg("options"), py::arg("cells"));
    m.def("ensemble", &ensemble, py::arg("options"), py::arg("runs"), py::arg("threads"), py::arg("keep") = py::none());
    m.def("packing_formats", &packing_formats);
}
