// The filling process (the paper's Fig. 2): snapshots of the packing after
// 1/K, 2/K, ... of its discs, and a contact sheet that tiles them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cairo_canvas.hpp"
#include "encode.hpp"
#include "pourpack/error.hpp"
#include "pourpack/render/frames.hpp"
#include "scene.hpp"

namespace pourpack::render {

namespace {

using namespace detail;

constexpr int kMaxFrames = 999;
constexpr double kSheetWidth = 1800.0;  // about the contact sheet's width, px
constexpr double kMaxTile = 480.0;      // longer side of a tile's box, px
constexpr int kGap = 10;
constexpr int kCaption = 26;

Packing prefix(const Packing& p, std::size_t m) {
    Packing q;
    q.box = p.box;
    q.x.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(m));
    q.y.assign(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(m));
    q.r.assign(p.r.begin(), p.r.begin() + static_cast<std::ptrdiff_t>(m));
    return q;
}

// The contacts among the first m discs (discs are placed in order, so these
// are the contacts the packing had when disc m came to rest), walls renumbered.
ContactGraph prefix_graph(const ContactGraph& g, std::size_t m) {
    const std::size_t n = g.discs();
    std::vector<Edge> edges;
    for (const Edge& e : g.edges()) {
        if (e.row < n) {
            if (e.row < m) edges.push_back(e);
        } else if (e.col < m) {
            edges.push_back({static_cast<std::uint32_t>(e.row - n + m), e.col});
        }
    }
    return ContactGraph(m, std::move(edges));
}

std::string frame_name(int k, int frames) {
    const std::size_t digits = std::max<std::size_t>(2, std::to_string(frames).size());
    std::string number = std::to_string(k);
    number.insert(0, digits - std::min(digits, number.size()), '0');
    return "frame_" + number + ".png";
}

}  // namespace

std::size_t frame_discs(std::size_t n, int frames, int k) noexcept {
    if (frames <= 0 || k <= 0) return 0;
    const auto kk = static_cast<unsigned long long>(std::min(k, frames));
    const auto kf = static_cast<unsigned long long>(frames);
    return static_cast<std::size_t>((kk * n + kf - 1) / kf);
}

void render_frames(const Packing& packing, const ContactGraph& graph, const RenderOptions& options, int frames,
                   const FileSink& sink) {
    const std::size_t n = packing.size();
    if (frames < 1 || frames > kMaxFrames)
        throw InputError("--frames: '" + std::to_string(frames) + "' is not in 1.." + std::to_string(kMaxFrames));
    if (n == 0) throw InputError("--frames: the packing has no discs");
    if (static_cast<std::size_t>(frames) > n)
        throw InputError("--frames: '" + std::to_string(frames) + "' is more than the " + std::to_string(n) + " discs");
    check_graph(packing, graph, options);
    const ImageLayout layout = image_layout(packing, options);
    const ColourScale scale = colour_scale(packing, options);

    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(frames))));
    const int rows = (frames + cols - 1) / cols;
    RenderOptions tile_options = options;
    tile_options.width_px = 0;
    tile_options.legend = false;
    tile_options.scale = std::min(kMaxTile, kSheetWidth / cols - 40.0) / std::max(layout.box_width, layout.box_height);
    const ImageLayout tile = image_layout(packing, tile_options);
    const int legend_h = options.legend && options.coloring != Coloring::None ? 64 : 0;
    const int sheet_w = cols * tile.width + (cols + 1) * kGap;
    const int sheet_h = rows * (tile.height + kCaption) + (rows + 1) * kGap + legend_h;
    EncodedSurface sheet(ImageFormat::Png, sheet_w, sheet_h);
    ContextPtr sheet_cr(cairo_create(sheet.surface()));
    CairoCanvas sheet_canvas(sheet_cr.get());
    sheet_canvas.fill_rect(0, 0, sheet_w, sheet_h, kBackground);

    DiscStyle last;
    for (int k = 1; k <= frames; ++k) {
        const std::size_t m = frame_discs(n, frames, k);
        const Packing shown = prefix(packing, m);
        const ContactGraph g = prefix_graph(graph, m);
        DiscStyle style = style_discs(shown, g, scale);
        {
            EncodedSurface surface(ImageFormat::Png, layout.width, layout.height);
            ContextPtr cr(cairo_create(surface.surface()));
            CairoCanvas canvas(cr.get());
            draw_scene(canvas, shown, g, style, layout, options.contacts, options.legend);
            check_cairo(cairo_status(cr.get()), "drawing a frame");
            cr.reset();
            sink(frame_name(k, frames), surface.finish());
        }
        const int col = (k - 1) % cols, row = (k - 1) / cols;
        const double gx = kGap + col * (tile.width + kGap), gy = kGap + row * (tile.height + kCaption + kGap);
        cairo_save(sheet_cr.get());
        cairo_translate(sheet_cr.get(), gx, gy);
        draw_scene(sheet_canvas, shown, g, style, tile, options.contacts, false);
        cairo_restore(sheet_cr.get());
        const std::string caption =
            std::to_string(k) + "/" + std::to_string(frames) + ":  " + std::to_string(m) + " discs";
        sheet_canvas.text(gx + tile.width / 2.0, gy + tile.height + 17.0, caption, 14.0, Align::Centre, 0x222222);
        if (k == frames) last = std::move(style);
    }
    if (legend_h > 0)
        draw_legend(sheet_canvas, last.legend, kGap + tile.margin, sheet_h - legend_h,
                    sheet_w - 2.0 * (kGap + tile.margin), legend_h - 8.0, 1.0);
    check_cairo(cairo_status(sheet_cr.get()), "drawing the contact sheet");
    sheet_cr.reset();
    sink("contact_sheet.png", sheet.finish());
}

}  // namespace pourpack::render
