// The filling process as pictures (the paper's Fig. 2): snapshots of the
// packing after 1/K, 2/K, ... of its discs, and a contact sheet tiling them.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/image.hpp"

namespace pourpack::render {

/// Discs shown in frame k of K (1-based): ceil(k * n / K).
std::size_t frame_discs(std::size_t n, int frames, int k) noexcept;

/// Receives one encoded file: its name inside the output folder and its bytes.
using FileSink = std::function<void(const std::string& name, const std::string& bytes)>;

/// The filling process: `frames` PNG snapshots "frame_01.png" ... (digits as
/// many as K needs) of the first frame_discs(n, K, k) discs, every one with the
/// full picture's layout and colour scales (order and radius keep their
/// colours from frame to frame; coordination and clusters are those of the
/// partial packing), then "contact_sheet.png": the K frames tiled in
/// ceil(sqrt K) columns, each captioned with its disc count, one legend below.
void render_frames(const Packing& packing, const ContactGraph& graph, const RenderOptions& options, int frames,
                   const FileSink& sink);

}  // namespace pourpack::render
