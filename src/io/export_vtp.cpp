// VTK XML PolyData (.vtp) for ParaView, written by hand: the XML header names
// each array and its offset into the appended data, which follows as base64
// blocks (each array: its UInt64 byte count, then its bytes, encoded
// separately as VTK does). Binary doubles, so every value is exact.

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/base64_stream.hpp"
#include "io/export_common.hpp"
#include "pourpack/export.hpp"
#include "pourpack/version.hpp"

namespace pourpack::io {

namespace {

struct ArrayHeader {
    const char* type;
    const char* name;
    int components;
    std::uint64_t bytes;
};

}  // namespace

void write_vtp(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box,
               const ExportMetadata& /*metadata*/) {
    detail::check_export(path, packing, graph, box);
    const std::size_t n = packing.size();
    const bool three = box.dimension == 3;

    // Particle-particle contacts become lines; wall contacts set the bits of
    // the `walls` array (bit k: the wall at node offset k).
    std::size_t lines = 0;
    std::vector<std::uint8_t> walls(n, 0);
    for (const Edge& e : graph.edges()) {
        if (e.row < n)
            ++lines;
        else
            walls[e.col] = static_cast<std::uint8_t>(walls[e.col] | (1u << (e.row - n)));
    }
    const std::vector<std::uint32_t> coordination = graph.coordination();

    const ArrayHeader arrays[] = {
        {"Int64", "id", 1, 8 * std::uint64_t{n}},
        {"Float64", "radius", 1, 8 * std::uint64_t{n}},
        {"Int32", "coordination", 1, 4 * std::uint64_t{n}},
        {"UInt8", "walls", 1, std::uint64_t{n}},
        {"Float64", "Points", 3, 24 * std::uint64_t{n}},
        {"Int64", "connectivity", 1, 8 * std::uint64_t{n}},
        {"Int64", "offsets", 1, 8 * std::uint64_t{n}},
        {"Int64", "connectivity", 1, 16 * std::uint64_t{lines}},
        {"Int64", "offsets", 1, 8 * std::uint64_t{lines}},
    };
    std::uint64_t offset = 0;
    std::string xml_arrays[9];
    for (int k = 0; k < 9; ++k) {
        const ArrayHeader& a = arrays[k];
        xml_arrays[k] = std::string("        <DataArray type=\"") + a.type + "\" Name=\"" + a.name + "\"" +
                        (a.components > 1 ? " NumberOfComponents=\"" + std::to_string(a.components) + "\"" : "") +
                        " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
        offset += detail::base64_size(8) + detail::base64_size(a.bytes);
    }

    std::string head = "<?xml version=\"1.0\"?>\n<!-- pourpack ";
    head += version;
    head += three ? ": spheres" : ": discs (z = 0)";
    head += "; point data: id, radius, coordination (particle-particle contacts), walls (bit mask of the walls touched: ";
    int bit = 1;
    for (const Wall w : box.walls()) {
        head += (bit > 1 ? ", " : "") + std::to_string(bit) + " " + box.name_of(w);
        bit *= 2;
    }
    head += "); lines: the particle-particle contacts";
    if (box.periodic) head += " (those across a periodic side span the box)";
    if (three && box.cylinder)
        head += "; container: cylinder of radius " + detail::shortest(box.cyl_radius) + " about the vertical axis x = y = " +
                detail::shortest(box.cyl_radius) + " (right, front and back touch nothing)";
    head += " -->\n";
    head += std::string("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"") +
            (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
            "\" header_type=\"UInt64\">\n  <PolyData>\n";
    head += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" + std::to_string(n) +
            "\" NumberOfLines=\"" + std::to_string(lines) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    head += "      <PointData Scalars=\"radius\">\n" + xml_arrays[0] + xml_arrays[1] + xml_arrays[2] + xml_arrays[3] +
            "      </PointData>\n";
    head += "      <Points>\n" + xml_arrays[4] + "      </Points>\n";
    head += "      <Verts>\n" + xml_arrays[5] + xml_arrays[6] + "      </Verts>\n";
    head += "      <Lines>\n" + xml_arrays[7] + xml_arrays[8] + "      </Lines>\n";
    head += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"base64\">\n   _";

    detail::AtomicFile out(path);
    out.append(head);
    detail::Base64Stream b64(out);
    int k = 0;
    auto begin_array = [&] {
        b64.value(arrays[k++].bytes);
        b64.end();
    };
    begin_array();
    for (std::size_t i = 0; i < n; ++i) b64.value(static_cast<std::int64_t>(i + 1));
    b64.end();
    begin_array();
    b64.write(packing.r.data(), 8 * n);
    b64.end();
    begin_array();
    for (std::size_t i = 0; i < n; ++i) b64.value(static_cast<std::int32_t>(coordination[i]));
    b64.end();
    begin_array();
    b64.write(walls.data(), n);
    b64.end();
    begin_array();
    for (std::size_t i = 0; i < n; ++i) {
        b64.value(packing.x[i]);
        b64.value(packing.y[i]);
        b64.value(three ? packing.z[i] : 0.0);
    }
    b64.end();
    begin_array();
    for (std::size_t i = 0; i < n; ++i) b64.value(static_cast<std::int64_t>(i));
    b64.end();
    begin_array();
    for (std::size_t i = 0; i < n; ++i) b64.value(static_cast<std::int64_t>(i + 1));
    b64.end();
    begin_array();
    for (const Edge& e : graph.edges()) {
        if (e.row >= n) continue;
        b64.value(static_cast<std::int64_t>(e.col));
        b64.value(static_cast<std::int64_t>(e.row));
    }
    b64.end();
    begin_array();
    for (std::size_t l = 0; l < lines; ++l) b64.value(static_cast<std::int64_t>(2 * (l + 1)));
    b64.end();
    out.append("\n  </AppendedData>\n</VTKFile>\n");
    out.commit();
}

}  // namespace pourpack::io
