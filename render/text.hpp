// Text via stb_easy_font: a tiny vector font made of quads, no texture and no
// font file, so frames render the same on every machine. This file is the only
// place that includes stb_easy_font.h (its functions are `static`).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "draw_list.hpp"

namespace gp::render {

// Size of `text` in pixels at `scale` (pixels per font unit).
float text_width(const std::string& text, float scale);
float text_height(float scale);   // cap height + descender of one line
float line_height(float scale);   // baseline-to-baseline distance

// The first of `options` that is at most max_width wide at `scale`, or "" if none is.
std::string fit_text(std::initializer_list<std::string> options, float max_width, float scale);

// Appends the text's quads as pairs of triangles (6 vertices each) to `tris`,
// for the GL backend. Returns the number of vertices appended.
int text_triangles(const TextItem& item, std::vector<Vec2>& tris);

}  // namespace gp::render
