#pragma once
// Private: owning handles for cairo objects, and small drawing helpers shared by the
// PNG renderer's parts. Never included from a public header.

#include "pe_rrtstar/report/colour_scheme.h"

#include <cairo.h>

#include <memory>
#include <string>

namespace pe_rrtstar::report_detail {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct PatternDeleter {
  void operator()(cairo_pattern_t* p) const { cairo_pattern_destroy(p); }
};

using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;
using PatternPtr = std::unique_ptr<cairo_pattern_t, PatternDeleter>;

/// An ARGB32 image surface of the given size.
/// \throws InputError if cairo cannot create it (size too large, out of memory).
SurfacePtr makeImageSurface(int width, int height);

/// A drawing context on `surface`.
ContextPtr makeContext(cairo_surface_t* surface);

/// Premultiplied native-endian ARGB32 pixel of a colour.
unsigned int premultipliedArgb(const Rgba& c);

inline void setColour(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

/// Horizontal text alignment about the anchor x.
enum class Align { kLeft, kCenter, kRight };

/// Draws `text` (UTF-8) with its baseline at y, in sans-serif of `size` pixels.
void drawText(cairo_t* cr, double x, double y, const std::string& text, double size, bool bold,
              Align align = Align::kLeft);

/// Fills the rectangle with the "no data" hatch (pale background, thin diagonal lines).
void fillNoDataHatch(cairo_t* cr, double x, double y, double w, double h);

}  // namespace pe_rrtstar::report_detail
