// Far field: the room (a textured box) and the clutter objects, one ray per pixel
// (2x2 on clutter), at the mid-exposure camera pose.
#include <algorithm>
#include <cmath>

#include "render_internal.hpp"

namespace tandem::render::detail {

namespace {

// The room, world NED: floor at z = 0, ceiling 3 m up, walls 6 m and 5 m from the origin.
constexpr float kX0 = -6, kX1 = 6, kY0 = -5, kY1 = 5, kZ0 = -3, kZ1 = 0;

float hash01(int a, int b, int c) {
  uint32_t h = uint32_t(a) * 73856093u ^ uint32_t(b) * 19349663u ^ uint32_t(c) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return float(h & 0xFFFFFF) / float(0x1000000);
}

// Inward normal of room face `face` (0/1: x walls, 2/3: y walls, 4: ceiling, 5: floor).
Vec3f room_normal(int face) {
  switch (face) {
    case 5:
      return Vec3f(0, 0, -1);
    case 4:
      return Vec3f(0, 0, 1);
    default: {
      const bool xwall = face < 2;
      return xwall ? Vec3f(face == 0 ? 1.0f : -1.0f, 0, 0) : Vec3f(0, face == 2 ? 1.0f : -1.0f, 0);
    }
  }
}

// Albedo of the room surface hit at p on face `face` (as room_normal()).
void room_surface(int face, const Vec3f& p, Vec3f* albedo) {
  switch (face) {
    case 5: {  // floor: 0.5 m tiles with grout
      const float u = p.x() / 0.5f, v = p.y() / 0.5f;
      const int iu = int(std::floor(u)), iv = int(std::floor(v));
      const float fu = u - float(iu), fv = v - float(iv);
      if (fu < 0.03f || fv < 0.03f) {
        *albedo = Vec3f(0.12f, 0.12f, 0.12f);
      } else {
        const float k = 0.8f + 0.4f * hash01(iu, iv, 5);
        *albedo = Vec3f(0.30f, 0.29f, 0.27f) * k;
      }
      return;
    }
    case 4:
      *albedo = Vec3f(0.75f, 0.75f, 0.74f);
      return;
    default: {  // walls: painted 1 m panels, a dark skirting board
      const bool xwall = face < 2;
      if (p.z() > -0.12f) {
        *albedo = Vec3f(0.22f, 0.22f, 0.23f);
        return;
      }
      const float along = xwall ? p.y() : p.x();
      const int panel = int(std::floor(along));
      const float k = 0.9f + 0.2f * hash01(panel, face, 1);
      *albedo = Vec3f(0.62f, 0.62f, 0.58f) * k;
      return;
    }
  }
}

}  // namespace

bool sphere_rect(const camera::CameraModel& cam, const Eigen::Vector3d& c, double r, int* x0,
                 int* y0, int* x1, int* y1) {
  const int w = cam.intrinsics().width, h = cam.intrinsics().height;
  if (c.z() < -r) return false;
  if (c.z() < r + 0.02) {
    *x0 = 0;
    *y0 = 0;
    *x1 = w - 1;
    *y1 = h - 1;
    return true;
  }
  Eigen::Vector2d p;
  cam.project(c, &p);
  const double rad =
      1.25 * std::max(cam.intrinsics().fx, cam.intrinsics().fy) * r / (c.z() - r) + 3.0;
  const double lim = 4.0 * (w + h);  // far outside: nothing to draw
  if (!(std::fabs(p.x()) < lim && std::fabs(p.y()) < lim)) return false;
  *x0 = std::max(0, int(std::floor(p.x() - rad)));
  *y0 = std::max(0, int(std::floor(p.y() - rad)));
  *x1 = std::min(w - 1, int(std::ceil(p.x() + rad)));
  *y1 = std::min(h - 1, int(std::ceil(p.y() + rad)));
  return *x0 <= *x1 && *y0 <= *y1;
}

void render_room(const Scene& s, const Eigen::Isometry3d& wc, Buffers* b) {
  const int w = b->w, h = b->h;
  if (!s.show_room) {
    for (auto& p : b->plane)
      std::fill(p.begin(), p.end(), 0.0f);
    return;
  }
  const Eigen::Matrix3f r = wc.linear().cast<float>();
  const Vec3f o = wc.translation().cast<float>();
  const Vec3f l = s.lighting.to_light_world.normalized().cast<float>();
  const Vec3f lf = s.lighting.fill_to_light_world.normalized().cast<float>();
  const Vec3f k = radiance_scale(s);
  const float amb = float(s.lighting.ambient), dif = float(s.lighting.diffuse);
  const float fill = float(s.lighting.fill);
  float face_shade[6];  // each face is flat: one shading level
  for (int f = 0; f < 6; ++f) {
    const Vec3f n = room_normal(f);
    face_shade[f] = amb + dif * std::max(0.0f, n.dot(l)) + fill * std::max(0.0f, n.dot(lf));
  }
  (void)h;
  for (int y = b->far[1]; y <= b->far[3]; ++y) {
    for (int x = b->far[0]; x <= b->far[2]; ++x) {
      const float* bp = b->bearing_px(x, y);
      const Vec3f d = r * Vec3f(bp[0], bp[1], bp[2]);
      const float tx = ((d.x() > 0 ? kX1 : kX0) - o.x()) / d.x();
      const float ty = ((d.y() > 0 ? kY1 : kY0) - o.y()) / d.y();
      const float tz = ((d.z() > 0 ? kZ1 : kZ0) - o.z()) / d.z();
      int face;
      float t;
      if (tx <= ty && tx <= tz) {
        t = tx;
        face = d.x() > 0 ? 1 : 0;
      } else if (ty <= tz) {
        t = ty;
        face = d.y() > 0 ? 3 : 2;
      } else {
        t = tz;
        face = d.z() > 0 ? 5 : 4;
      }
      Vec3f albedo;
      room_surface(face, o + t * d, &albedo);
      const float shade = face_shade[face];
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      for (int c = 0; c < 3; ++c)
        b->plane[size_t(c)][i] = k[c] * albedo[c] * shade;
    }
  }
}

namespace {

// A clutter object in the camera frame.
struct ClutterView {
  ClutterShape shape;
  Vec3f c, n, u, v;  // centre (m), normal, in-plane axes
  float su, sv;      // half sizes along u and v (m); a sphere's radius in su
};

// The surface normal facing the camera where `bd` meets the object, or false.
inline bool hit_clutter(const ClutterView& o, const Vec3f& bd, Vec3f* normal) {
  if (o.shape == ClutterShape::Sphere) {
    const float tb = bd.dot(o.c);
    const float disc = tb * tb - o.c.squaredNorm() + o.su * o.su;
    if (disc < 0) return false;
    const float t = tb - std::sqrt(disc);
    if (t <= 0) return false;
    *normal = (t * bd - o.c) / o.su;
    return true;
  }
  const float den = o.n.dot(bd);
  if (std::fabs(den) < 1e-6f) return false;
  const float t = o.n.dot(o.c) / den;
  if (t <= 0) return false;
  const Vec3f qv = t * bd - o.c;
  const float a = qv.dot(o.u), bb = qv.dot(o.v);
  bool inside;
  if (o.shape == ClutterShape::Disc) {
    inside = a * a + bb * bb <= o.su * o.su;
  } else if (o.shape == ClutterShape::Rectangle) {
    inside = std::fabs(a) <= o.su && std::fabs(bb) <= o.sv;
  } else {  // isosceles triangle, apex at +v
    inside = bb >= -o.sv && bb <= o.sv && std::fabs(a) <= o.su * (o.sv - bb) / (2 * o.sv);
  }
  if (!inside) return false;
  *normal = den > 0 ? Vec3f(-o.n) : o.n;
  return true;
}

// The lighting in the camera frame, as the clutter shader uses it.
struct FarLight {
  Vec3f l, lf, k;  // key and fill light directions, radiance scale
  float amb, dif, fill;
};

// A cone around an object's bounding sphere, widened by two ray steps: a pixel whose
// centre's bearing lies outside it has no sample that can hit the object (the margin, a
// pixel's angle or more, dwarfs float error). `on` false: no such cone (camera inside).
struct MissCone {
  Vec3f axis = Vec3f::Zero();
  float cos_max = -2;
  bool on = false;
};

MissCone miss_cone(const ClutterObject& obj, const Eigen::Vector3d& centre_cam, double bound,
                   double ray_step_rad) {
  MissCone m;
  // Flat shapes: the in-plane axes are orthonormal only if u lies in the plane; the
  // shape's extent grows as 1 / |n x u| otherwise.
  const double in_plane =
      obj.shape == ClutterShape::Sphere
          ? 1.0
          : obj.normal_world.normalized().cross(obj.u_world.normalized()).norm();
  const double d = centre_cam.norm();
  if (!(in_plane >= 0.5) || !(d > 0)) return m;
  const double r = 1.001 * bound / in_plane;
  if (r >= 0.999 * d) return m;
  const double half_angle = std::asin(r / d) + 2.0 * ray_step_rad;
  if (half_angle >= M_PI) return m;
  m.axis = (centre_cam / d).cast<float>();
  m.cos_max = float(std::cos(half_angle));
  m.on = true;
  return m;
}

// Draws one object over what is already there: 2x2 samples a pixel, the ones that miss
// keep the pixel's radiance.
void draw_clutter_object(const ClutterView& o, const Vec3f& col, const FarLight& lt,
                         const MissCone& cone, const Eigen::Vector4i& r, Buffers* b) {
  const int w = b->w;
  for (int y = r[1]; y <= r[3]; ++y) {
    for (int x = r[0]; x <= r[2]; ++x) {
      if (cone.on) {
        const float* bp = b->bearing_px(x, y);
        if (bp[0] * cone.axis[0] + bp[1] * cone.axis[1] + bp[2] * cone.axis[2] < cone.cos_max)
          continue;
      }
      Vec3f acc = Vec3f::Zero();
      int hits = 0;
      for (int q = 0; q < 4; ++q) {
        const Vec3f bd = b->bearing_at(x, y, (q & 1) ? 0.25f : -0.25f, (q & 2) ? 0.25f : -0.25f);
        Vec3f normal;
        if (!hit_clutter(o, bd, &normal)) continue;
        const float shade = lt.amb + lt.dif * std::max(0.0f, normal.dot(lt.l)) +
                            lt.fill * std::max(0.0f, normal.dot(lt.lf));
        acc += col * shade;
        ++hits;
      }
      if (hits == 0) continue;
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      for (int ch = 0; ch < 3; ++ch) {
        float& p = b->plane[size_t(ch)][i];
        p = (acc[ch] + float(4 - hits) * p) * 0.25f;
      }
    }
  }
}

}  // namespace

void render_clutter(const Scene& s, const Eigen::Isometry3d& wc,
                    const std::vector<ClutterObject>& objects, Buffers* b) {
  const Eigen::Isometry3d cw = wc.inverse();
  const Eigen::Matrix3d rcw = cw.linear();
  FarLight lt;
  lt.l = (rcw * s.lighting.to_light_world.normalized()).cast<float>();
  lt.lf = (rcw * s.lighting.fill_to_light_world.normalized()).cast<float>();
  lt.k = radiance_scale(s);
  lt.amb = float(s.lighting.ambient);
  lt.dif = float(s.lighting.diffuse);
  lt.fill = float(s.lighting.fill);
  // Painter's order: farthest first.
  std::vector<std::pair<double, const ClutterObject*>> order;
  for (const auto& o : objects)
    order.emplace_back((cw * o.centre_world).norm(), &o);
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b2) { return a.first > b2.first; });
  for (const auto& [dist, obj] : order) {
    const Eigen::Vector3d cd = cw * obj->centre_world;
    ClutterView o;
    o.shape = obj->shape;
    o.c = cd.cast<float>();
    o.n = (rcw * obj->normal_world).normalized().cast<float>();
    o.u = (rcw * obj->u_world).normalized().cast<float>();
    o.v = o.n.cross(o.u);
    o.su = float(obj->size_u_m);
    o.sv = float(obj->size_v_m);
    const double bound = obj->shape == ClutterShape::Sphere
                             ? obj->size_u_m
                             : std::hypot(obj->size_u_m, obj->size_v_m);
    int x0, y0, x1, y1;
    if (!sphere_rect(s.camera, cd, bound, &x0, &y0, &x1, &y1)) continue;
    const Eigen::Vector4i r(std::max(x0, b->far[0]), std::max(y0, b->far[1]),
                            std::min(x1, b->far[2]), std::min(y1, b->far[3]));
    draw_clutter_object(o, lt.k.cwiseProduct(obj->albedo.cast<float>()), lt,
                        miss_cone(*obj, cd, bound, b->ray_step_rad), r, b);
  }
}

namespace {

// Shape and size (m) of a clutter object: spheres, discs, rectangles, triangles.
void draw_shape(Rng* rng, ClutterObject* o) {
  const double shape_draw = rng->uniform();
  o->shape = shape_draw < 0.25   ? ClutterShape::Sphere
             : shape_draw < 0.45 ? ClutterShape::Disc
             : shape_draw < 0.80 ? ClutterShape::Rectangle
                                 : ClutterShape::Triangle;
  switch (o->shape) {
    case ClutterShape::Sphere:
      o->size_u_m = o->size_v_m = rng->uniform(0.02, 0.15);
      break;
    case ClutterShape::Disc:
      o->size_u_m = o->size_v_m = rng->uniform(0.02, 0.20);
      break;
    case ClutterShape::Rectangle:
      o->size_u_m = rng->uniform(0.02, 0.30);
      o->size_v_m = o->size_u_m * rng->uniform(0.1, 1.0);
      break;
    case ClutterShape::Triangle:
      o->size_u_m = rng->uniform(0.04, 0.20);
      o->size_v_m = rng->uniform(0.04, 0.25);
      break;
  }
}

// The object's colour: orange-ish ones that are not the balls' (hue in raw camera RGB
// 3-15 deg for the reds and pinks, 50-70 deg for yellows, browns and skin; the balls are
// at 32 deg), the balls' own orange (only on shapes that are not round), and neutral ones.
void draw_colour(const Scene& s, Rng* rng, ClutterObject* o) {
  static const Albedo kOrangeish[] = {{0.70, 0.06, 0.05}, {0.85, 0.18, 0.04}, {0.90, 0.60, 0.05},
                                      {0.85, 0.75, 0.08}, {0.45, 0.30, 0.12}, {0.45, 0.30, 0.16},
                                      {0.62, 0.45, 0.35}, {0.85, 0.35, 0.40}};
  static const Albedo kNeutral[] = {{0.80, 0.80, 0.78}, {0.40, 0.40, 0.40}, {0.05, 0.05, 0.05},
                                    {0.10, 0.20, 0.60}, {0.15, 0.50, 0.15}, {0.10, 0.45, 0.50}};
  const bool round = o->shape == ClutterShape::Sphere || o->shape == ClutterShape::Disc;
  const double colour_draw = rng->uniform();
  const double bright = rng->uniform(0.7, 1.05);
  if (colour_draw < s.clutter.orange_fraction) {
    const bool own_orange = !round && rng->uniform() < 0.3;
    if (own_orange) {
      o->albedo = s.ball_albedo;
      // Elongated: strips of tape, cables, the side of a box.
      if (o->shape == ClutterShape::Rectangle) o->size_v_m = o->size_u_m * rng->uniform(0.1, 0.4);
    } else {
      o->albedo = kOrangeish[rng->below(8)];
    }
  } else {
    o->albedo = kNeutral[rng->below(6)];
  }
  o->albedo = (o->albedo * bright).cwiseMin(0.95);
}

bool inside_room(const ClutterObject& o) {
  const Eigen::Vector3d& p = o.centre_world;
  const double r_in = o.shape == ClutterShape::Sphere ? o.size_u_m : 0.02;
  return !(p.x() < -6 + r_in || p.x() > 6 - r_in || p.y() < -5 + r_in || p.y() > 5 - r_in ||
           p.z() < -3 + r_in || p.z() > -r_in);
}

// Flat shapes face the camera (`to_cam`, world) within 60 degrees, at a random in-plane angle.
void draw_orientation(Rng* rng, const Eigen::Vector3d& to_cam, ClutterObject* o) {
  Eigen::Vector3d axis = to_cam.unitOrthogonal();
  axis = Eigen::AngleAxisd(rng->uniform(0, 2 * M_PI), to_cam) * axis;
  o->normal_world = Eigen::AngleAxisd(rng->uniform(0, M_PI / 3), axis) * to_cam;
  o->u_world = Eigen::AngleAxisd(rng->uniform(0, 2 * M_PI), o->normal_world) *
               o->normal_world.unitOrthogonal();
}

// Whether the object at `c_cam` (camera frame) would cover the leader's rectangle `keep`
// grown by `m` px.
bool covers(const camera::CameraModel& cam, const ClutterObject& o, const Eigen::Vector3d& c_cam,
            const Eigen::Vector4i& keep, int m) {
  int x0, y0, x1, y1;
  const double bound =
      o.shape == ClutterShape::Sphere ? o.size_u_m : std::hypot(o.size_u_m, o.size_v_m);
  return sphere_rect(cam, c_cam, bound, &x0, &y0, &x1, &y1) && x1 >= keep[0] - m &&
         x0 <= keep[2] + m && y1 >= keep[1] - m && y0 <= keep[3] + m;
}

// One attempt at an object: a random pixel and distance, shape, colour; false when it
// lands outside the room or on the leader (the draws made so far stay drawn).
bool try_clutter(const Scene& s, Rng* rng, const Eigen::Vector4i& keep, bool keep_out,
                 double min_distance_m, ClutterObject* o) {
  const int w = s.camera.intrinsics().width, h = s.camera.intrinsics().height;
  const double pu = rng->uniform(0, w), pv = rng->uniform(0, h);
  const Eigen::Vector3d bearing = s.camera.pixel_to_bearing({pu, pv});
  const double dist =
      rng->uniform(min_distance_m, std::max(min_distance_m + 0.1, s.clutter.max_distance_m));
  draw_shape(rng, o);
  draw_colour(s, rng, o);
  const Eigen::Vector3d c_cam = bearing * dist;
  const Eigen::Isometry3d& wc = s.world_from_camera;
  o->centre_world = wc * c_cam;
  if (!inside_room(*o)) return false;
  draw_orientation(rng, -(wc.linear() * bearing), o);
  return !(keep_out && covers(s.camera, *o, c_cam, keep, s.clutter.keep_out_margin_px));
}

}  // namespace

std::vector<ClutterObject> place_clutter(const Scene& s, Rng* rng, const Eigen::Vector4i& keep,
                                         double min_distance_m) {
  std::vector<ClutterObject> out;
  const bool keep_out = s.clutter.keep_out_leader && keep[0] <= keep[2];
  for (int i = 0; i < s.clutter.count; ++i) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      ClutterObject o;
      if (!try_clutter(s, rng, keep, keep_out, min_distance_m, &o)) continue;
      out.push_back(o);
      break;
    }
  }
  return out;
}

}  // namespace tandem::render::detail
