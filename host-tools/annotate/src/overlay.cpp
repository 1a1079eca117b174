#include "tandem/annotate/overlay.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

namespace tandem::annotate {

OverlayStyle ball_names_by_y(const geometry::CameraMount& mount) {
  // Body left (FRD -y) in the image: along +y, the left ball has the largest y.
  const Eigen::Vector3d left =
      mount.body_from_camera.linear().transpose() * Eigen::Vector3d(0, -1, 0);
  OverlayStyle s;
  const bool left_down = left.y() >= 0;
  s.names[0] = left_down ? "R" : "L";
  s.names[1] = "M";
  s.names[2] = left_down ? "L" : "R";
  return s;
}

namespace {

// The view as a cairo RGB24 surface (0x00RRGGBB words) and back.
cairo_surface_t* to_surface(const ViewImage& v) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, v.width, v.height);
  cairo_surface_flush(s);
  uint8_t* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < v.height; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + size_t(y) * size_t(stride));
    const uint8_t* p = &v.rgb[size_t(y) * size_t(v.width) * 3];
    for (int x = 0; x < v.width; ++x, p += 3)
      row[x] = (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
  }
  cairo_surface_mark_dirty(s);
  return s;
}

void from_surface(cairo_surface_t* s, ViewImage* v) {
  cairo_surface_flush(s);
  const uint8_t* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < v->height; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + size_t(y) * size_t(stride));
    uint8_t* p = &v->rgb[size_t(y) * size_t(v->width) * 3];
    for (int x = 0; x < v->width; ++x, p += 3) {
      p[0] = uint8_t(row[x] >> 16);
      p[1] = uint8_t(row[x] >> 8);
      p[2] = uint8_t(row[x]);
    }
  }
}

// Text with a dark outline so it reads on any background.
void outlined_text(cairo_t* cr, double x, double y, const std::string& text, double r, double g,
                   double b) {
  cairo_move_to(cr, x, y);
  cairo_text_path(cr, text.c_str());
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke_preserve(cr);
  cairo_set_source_rgb(cr, r, g, b);
  cairo_fill(cr);
}

// Frame-pixel box corners -> the view's axis-aligned box (any quarter turn).
void view_box(const ViewImage& v, double x0, double y0, double x1, double y1, double* bx,
              double* by, double* bw, double* bh) {
  double ax, ay, cx, cy;
  v.to_view(x0 - 0.5, y0 - 0.5, &ax, &ay);
  v.to_view(x1 + 0.5, y1 + 0.5, &cx, &cy);
  *bx = std::min(ax, cx);
  *by = std::min(ay, cy);
  *bw = std::fabs(cx - ax);
  *bh = std::fabs(cy - ay);
}

}  // namespace

void draw_detection(ViewImage* view, const vision::Detection& d,
                    const std::vector<RegionBox>& rejected, const std::vector<std::string>& text,
                    const OverlayStyle& style) {
  cairo_surface_t* surf = to_surface(*view);
  cairo_t* cr = cairo_create(surf);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  const double s = view->scale;
  // Regions of marker colour the detector did not report: magenta boxes.
  cairo_set_line_width(cr, 1.5);
  for (const RegionBox& r : rejected) {
    bool reported = false;
    for (int i = 0; i < d.count; ++i) {
      const auto& m = d.markers[size_t(i)];
      reported |= m.x_px >= r.x0_px && m.x_px <= r.x1_px && m.y_px >= r.y0_px && m.y_px <= r.y1_px;
    }
    if (reported) continue;
    double bx, by, bw, bh;
    view_box(*view, r.x0_px, r.y0_px, r.x1_px, r.y1_px, &bx, &by, &bw, &bh);
    cairo_set_source_rgb(cr, 1.0, 0.1, 1.0);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_stroke(cr);
  }
  double mr = 0.2, mg = 1.0, mb = 0.2;  // ok: green
  if (d.status == vision::DetectionStatus::Ambiguous) mr = 1.0, mg = 0.9, mb = 0.1;
  if (d.status != vision::DetectionStatus::Ok && d.status != vision::DetectionStatus::Ambiguous)
    mr = 1.0, mg = 0.25, mb = 0.2;
  cairo_set_font_size(cr, 9.0 * s);
  for (int i = 0; i < d.count; ++i) {
    const auto& m = d.markers[size_t(i)];
    double cx, cy;
    view->to_view(m.x_px, m.y_px, &cx, &cy);
    const double rad = std::max(2.0, double(m.radius_px)) * s;
    cairo_set_source_rgb(cr, mr, mg, mb);
    cairo_set_line_width(cr, 1.5);
    cairo_arc(cr, cx, cy, rad, 0, 2 * M_PI);
    cairo_stroke(cr);
    const double arm = std::max(3.0, 0.4 * rad);
    cairo_move_to(cr, cx - arm, cy);
    cairo_line_to(cr, cx + arm, cy);
    cairo_move_to(cr, cx, cy - arm);
    cairo_line_to(cr, cx, cy + arm);
    cairo_stroke(cr);
    outlined_text(cr, cx + rad + 3, cy - rad - 2, style.names[i], mr, mg, mb);
  }
  // Text box at the top left.
  const double fs = 8.0 * s;
  cairo_set_font_size(cr, fs);
  double box_w = 0;
  for (const auto& line : text) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, line.c_str(), &e);
    box_w = std::max(box_w, e.x_advance);
  }
  if (!text.empty()) {
    cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
    cairo_rectangle(cr, 0, 0, box_w + 2 * fs, (double(text.size()) + 0.6) * 1.3 * fs);
    cairo_fill(cr);
  }
  for (size_t i = 0; i < text.size(); ++i) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, fs, (double(i) + 1.2) * 1.3 * fs);
    cairo_show_text(cr, text[i].c_str());
  }
  cairo_destroy(cr);
  from_surface(surf, view);
  cairo_surface_destroy(surf);
}

}  // namespace tandem::annotate
