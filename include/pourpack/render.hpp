// Pictures and plots (issue 4), one header per concept:
//   render/colour.hpp   the colourings of the discs and their palettes
//   render/format.hpp   PNG, SVG, PDF
//   render/image.hpp    the picture of a packing: size rule, drawing, files
//   render/frames.hpp   the filling process as snapshots and a contact sheet
//   render/figure.hpp   figures (panels of bars and series) and their drawing
//   render/plots.hpp    the plots of the analysis as figures
//   render/spheres.hpp  pictures of 3D packings: perspective view, slices
// This header includes them all.
#pragma once

#include "pourpack/render/colour.hpp"
#include "pourpack/render/figure.hpp"
#include "pourpack/render/format.hpp"
#include "pourpack/render/frames.hpp"
#include "pourpack/render/image.hpp"
#include "pourpack/render/plots.hpp"
#include "pourpack/render/spheres.hpp"
