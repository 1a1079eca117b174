// Near field: the leader (AR.Drone 1.0 indoor hull from ellipsoids and tubes, the
// marker's three balls and their mast rods), ray-cast at every sub-frame time.
#include <algorithm>
#include <cmath>

#include "float4.hpp"
#include "render_internal.hpp"

namespace tandem::render::detail {

namespace {

enum class Kind : uint8_t { Ball, Ellipsoid, Tube };

// A primitive in the leader body frame (FRD). Ellipsoid: semi-axes; tube (open
// cylinder wall along the local z axis): (radius, radius, half height).
struct Prim {
  Kind kind;
  Eigen::Vector3d centre;
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  // body_from_local
  Eigen::Vector3d semi;
  Albedo albedo;
  int ball = -1;
  bool mast = false;  // a rod holding a ball: part of the marker, not an occluder
  double bound() const {
    return kind == Kind::Tube ? std::hypot(semi.x(), semi.z()) : semi.maxCoeff();
  }
};

std::vector<Prim> leader_prims(const Scene& s) {
  std::vector<Prim> p;
  const Albedo foam(0.78, 0.78, 0.75), dark(0.10, 0.10, 0.11), grey(0.20, 0.20, 0.20),
      black(0.05, 0.05, 0.05);
  if (s.show_pattern) {
    const Eigen::Vector3d balls[3] = {s.pattern.left, s.pattern.middle, s.pattern.right};
    for (int i = 0; i < 3; ++i) {
      Prim b{Kind::Ball,
             s.pattern.leader_from_pattern * balls[i],
             Eigen::Matrix3d::Identity(),
             Eigen::Vector3d::Constant(s.pattern.ball_radius_m),
             s.ball_albedo,
             i};
      p.push_back(b);
    }
    if (s.show_hull) {
      // Thin black rods from the canopy up to each ball.
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d c = p[size_t(i)].centre;
        const double top = c.z() + 0.5 * s.pattern.ball_radius_m, bottom = -0.045;
        if (top >= bottom) continue;
        p.push_back({Kind::Tube, Eigen::Vector3d(c.x(), c.y(), 0.5 * (top + bottom)),
                     Eigen::Matrix3d::Identity(),
                     Eigen::Vector3d(0.004, 0.004, 0.5 * (bottom - top)), black, -1, true});
      }
    }
  }
  if (s.show_hull) {
    p.push_back(
        {Kind::Ellipsoid, {0, 0, -0.01}, Eigen::Matrix3d::Identity(), {0.20, 0.075, 0.05}, foam});
    p.push_back(
        {Kind::Ellipsoid, {0, 0, 0.03}, Eigen::Matrix3d::Identity(), {0.16, 0.06, 0.035}, dark});
    for (int sx = -1; sx <= 1; sx += 2) {
      for (int sy = -1; sy <= 1; sy += 2) {
        p.push_back({Kind::Tube,
                     {0.135 * sx, 0.135 * sy, 0.0},
                     Eigen::Matrix3d::Identity(),
                     {0.10, 0.10, 0.02},
                     foam});
        const Eigen::Matrix3d arm =
            Eigen::AngleAxisd(std::atan2(double(sy), double(sx)), Eigen::Vector3d::UnitZ())
                .toRotationMatrix();
        p.push_back(
            {Kind::Ellipsoid, {0.0675 * sx, 0.0675 * sy, 0.0}, arm, {0.10, 0.012, 0.008}, grey});
      }
    }
  }
  for (const Scene::GuardRing& g : s.extra_guards) {
    p.push_back({Kind::Tube,
                 g.centre_leader_m,
                 Eigen::Matrix3d::Identity(),
                 {g.radius_m, g.radius_m, g.half_height_m},
                 foam});
  }
  return p;
}

// One primitive at one sub-frame, in the camera frame (balls) or as a ray transform.
struct Posed {
  // ball
  Vec3f c;
  float c2mr2 = 0, r = 0, cos_in = 0, cos_lo = 0, cos_hi = 0;
  Vec3f chat;
  // ellipsoid / tube: local ray = o + t * (m * bearing)
  Eigen::Matrix3f m, n_to_cam;
  Vec3f o;
  float oo1 = 0;
  float tube_cc = 0;  // tube: |o_xy|^2 - radius^2, the ray's constant term
};

constexpr int kMaxSub = 16;

inline Vec3f mul(const Eigen::Matrix3f& m, const Vec3f& v) {
  return Vec3f(m(0, 0) * v[0] + m(0, 1) * v[1] + m(0, 2) * v[2],
               m(1, 0) * v[0] + m(1, 1) * v[1] + m(1, 2) * v[2],
               m(2, 0) * v[0] + m(2, 1) * v[1] + m(2, 2) * v[2]);
}

// Pixel rectangle of a primitive (camera_from_leader `cl`): balls by their bounding
// sphere; hull parts by the corners, edge midpoints and face centres of their local box
// (the flat rotor guards seen edge-on cover far fewer pixels than their bounding spheres).
bool prim_rect(const camera::CameraModel& cam, const Eigen::Isometry3d& cl, const Prim& p,
               Eigen::Vector4i* r) {
  int x0, y0, x1, y1;
  if (p.kind == Kind::Ball) {
    if (!sphere_rect(cam, cl * p.centre, p.bound(), &x0, &y0, &x1, &y1)) return false;
    *r = Eigen::Vector4i(x0, y0, x1, y1);
    return true;
  }
  const Eigen::Vector3d half =
      p.kind == Kind::Tube ? Eigen::Vector3d(p.semi.x(), p.semi.x(), p.semi.z()) : p.semi;
  const int w = cam.intrinsics().width, h = cam.intrinsics().height;
  double bx0 = 1e30, by0 = 1e30, bx1 = -1e30, by1 = -1e30;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        const Eigen::Vector3d c =
            cl * (p.centre + p.rot * Eigen::Vector3d(i * half.x(), j * half.y(), k * half.z()));
        if (c.z() < 0.05) {  // reaches behind the camera: anywhere
          *r = Eigen::Vector4i(0, 0, w - 1, h - 1);
          return true;
        }
        Eigen::Vector2d px;
        cam.project(c, &px);
        bx0 = std::min(bx0, px.x());
        by0 = std::min(by0, px.y());
        bx1 = std::max(bx1, px.x());
        by1 = std::max(by1, px.y());
      }
    }
  }
  const double lim = 4.0 * (w + h);
  if (!(bx1 > -lim && bx0 < lim && by1 > -lim && by0 < lim)) return false;
  x0 = std::max(0, int(std::floor(bx0)) - 3);
  y0 = std::max(0, int(std::floor(by0)) - 3);
  x1 = std::min(w - 1, int(std::ceil(bx1)) + 3);
  y1 = std::min(h - 1, int(std::ceil(by1)) + 3);
  if (x0 > x1 || y0 > y1) return false;
  *r = Eigen::Vector4i(x0, y0, x1, y1);
  return true;
}

// Grows `r` to cover `q` (both x0, y0, x1, y1 inclusive).
void cover(Eigen::Vector4i* r, const Eigen::Vector4i& q) {
  *r = Eigen::Vector4i(std::min((*r)[0], q[0]), std::min((*r)[1], q[1]), std::max((*r)[2], q[2]),
                       std::max((*r)[3], q[3]));
}

// A ball in the camera frame; `band` (rad) marks the ring around its silhouette that is
// supersampled.
void pose_ball(const Prim& p, const Eigen::Vector3d& cc, double band, Posed* q) {
  const double r = p.semi.x(), d = cc.norm();
  q->c = cc.cast<float>();
  q->r = float(r);
  q->c2mr2 = float(cc.squaredNorm() - r * r);
  q->chat = (cc / d).cast<float>();
  const double alpha = std::asin(std::min(1.0, r / d));
  q->cos_in = float(std::cos(alpha));
  q->cos_lo = float(std::cos(std::min(M_PI, alpha + band)));
  q->cos_hi = float(std::cos(std::max(0.0, alpha - band)));
}

// An ellipsoid or tube as the transform of a camera ray into its unit local frame
// (`lc`: leader_from_camera rotation, `cam_in_leader`: the camera's position).
void pose_hull(const Prim& p, const Eigen::Isometry3d& cl, const Eigen::Matrix3d& lc,
               const Eigen::Vector3d& cam_in_leader, Posed* q) {
  const Eigen::Vector3d inv_semi =
      p.kind == Kind::Ellipsoid ? Eigen::Vector3d(p.semi.cwiseInverse()) : Eigen::Vector3d::Ones();
  const Eigen::Matrix3d to_local = inv_semi.asDiagonal() * p.rot.transpose();
  q->m = (to_local * lc).cast<float>();
  q->o = (to_local * (cam_in_leader - p.centre)).cast<float>();
  q->oo1 = q->o.squaredNorm() - 1.0f;
  q->tube_cc = q->o.x() * q->o.x() + q->o.y() * q->o.y() - p.semi.x() * p.semi.x();
  // Local normal -> camera: a gradient transforms with the inverse transpose.
  q->n_to_cam = (cl.linear() * p.rot * inv_semi.asDiagonal()).cast<float>();
}

// Ray parameter of the first hit of `bd` (unit bearing, camera frame) on a primitive, or
// false.
inline bool intersect(const Prim& p, const Posed& q, const Vec3f& bd, float* tt) {
  if (p.kind == Kind::Ball) {
    const float tb = bd.dot(q.c);
    const float disc = tb * tb - q.c2mr2;
    if (disc < 0) return false;
    *tt = tb - std::sqrt(disc);
    return *tt > 0;
  }
  const Vec3f d = mul(q.m, bd);
  if (p.kind == Kind::Ellipsoid) {
    const float a = d.squaredNorm(), hb = q.o.dot(d);
    const float disc = hb * hb - a * q.oo1;
    if (disc < 0) return false;
    *tt = (-hb - std::sqrt(disc)) / a;
    return *tt > 0;
  }
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12f) return false;
  const float hb = q.o.x() * d.x() + q.o.y() * d.y();
  const float disc = hb * hb - a * q.tube_cc;
  if (disc < 0) return false;
  const float sq = std::sqrt(disc);
  const float half = float(p.semi.z());
  float t1 = (-hb - sq) / a;
  if (!(t1 > 0 && std::fabs(q.o.z() + t1 * d.z()) <= half)) {
    t1 = (-hb + sq) / a;
    if (!(t1 > 0 && std::fabs(q.o.z() + t1 * d.z()) <= half)) return false;
  }
  *tt = t1;
  return true;
}

// The scene's lighting as the shader uses it.
struct Shading {
  Vec3f kk;  // radiance per unit albedo and shade
  float amb, dif, fill, spec, shin;
  Vec3f light[kMaxSub], fill_light[kMaxSub];  // camera frame, per sub-frame
};

// v / d as Eigen computes it (each component divided), the three divisions in one vector
// instruction (GCC/Clang vector extension: IEEE per lane, the same quotients).
inline Vec3f divided(const Vec3f& v, float d) {
  const Float4 q = Float4{v[0], v[1], v[2], 0} / Float4{d, d, d, d};
  return Vec3f(q[0], q[1], q[2]);
}

// v.normalized() as Eigen computes it: v / sqrt(|v|^2), v itself when |v|^2 is not positive.
inline Vec3f normalized(const Vec3f& v) {
  const float z = v.squaredNorm();
  return z > 0 ? divided(v, std::sqrt(z)) : v;
}

// Outward surface normal (camera frame) where `bd` meets the primitive at `tt`.
inline Vec3f normal_at(const Prim& p, const Posed& q, const Vec3f& bd, float tt) {
  if (p.kind == Kind::Ball) return divided(tt * bd - q.c, q.r);
  const Vec3f d = mul(q.m, bd);
  Vec3f lp = q.o + tt * d;
  if (p.kind == Kind::Tube) {
    lp.z() = 0;
    if (lp.dot(d) > 0) lp = -lp;  // the inner wall faces the other way
  }
  return normalized(mul(q.n_to_cam, lp));
}

// Ambient + diffuse (key and fill light) + the balls' specular highlight, at sub-frame t.
inline Vec3f shade(const Shading& sh, const Prim& p, const Posed& q, const Vec3f& bd, float tt,
                   int t) {
  const Vec3f nrm = normal_at(p, q, bd, tt);
  const float nl = nrm.dot(sh.light[t]);
  float level = sh.amb + sh.dif * std::max(0.0f, nl);
  if (sh.fill > 0) level += sh.fill * std::max(0.0f, nrm.dot(sh.fill_light[t]));
  Vec3f col = sh.kk.cwiseProduct(p.albedo.cast<float>()) * level;
  if (p.kind == Kind::Ball && sh.spec > 0 && nl > 0) {
    const Vec3f refl = 2.0f * nl * nrm - sh.light[t];
    const float rv = -refl.dot(bd);
    if (rv > 0) col += sh.kk * (sh.spec * std::pow(rv, sh.shin));
  }
  return col;
}

// Sample layouts. Near a ball's edge: a centred g x g grid at every sub-frame (g = 4 for
// one sub-frame, 3 for two, 2 beyond), so that no sub-frame favours a side of the pixel
// (a spatial offset correlated with time would shorten the blur). Elsewhere one sample
// per sub-frame, on a 2x2 pattern when there are several.
struct SampleLayout {
  explicit SampleLayout(int n_sub)
      : grid(n_sub == 1   ? 4
             : n_sub == 2 ? 3
                          : 2),
        per_sub(grid * grid),
        n_edge(n_sub * per_sub),
        off_edge(static_cast<size_t>(per_sub)) {
    for (int j = 0; j < per_sub; ++j) {
      off_edge[size_t(j)][0] = (float(j % grid) + 0.5f) / float(grid) - 0.5f;
      off_edge[size_t(j)][1] = (float(j / grid) + 0.5f) / float(grid) - 0.5f;
    }
  }
  int grid, per_sub, n_edge;
  std::vector<std::array<float, 2>> off_edge;
  static constexpr float kOff4[4][2] = {
      {-0.25f, -0.25f}, {0.25f, -0.25f}, {-0.25f, 0.25f}, {0.25f, 0.25f}};
};

// The leader ray-cast over the exposure: its primitives posed at every sub-frame, then
// each pixel of their rectangles sampled and shaded over the far field.
class LeaderPass {
 public:
  LeaderPass(const Scene& s, const std::vector<Prim>& prims, const std::vector<double>& tau,
             const Buffers& b)
      : prims_(prims),
        n_sub_(std::clamp(int(tau.size()), 1, kMaxSub)),
        np_(int(prims.size())),
        posed_(size_t(np_)),
        rects_(size_t(np_), Eigen::Vector4i(b.w, b.h, -1, -1)),
        layout_(n_sub_) {
    const double f = std::max(s.camera.intrinsics().fx, s.camera.intrinsics().fy);
    const double band = 2.5 / f;  // rad: supersample within ~2.5 px of a ball's silhouette
    for (int k = 0; k < n_sub_; ++k)
      pose_subframe(s, k, tau[size_t(k)], band);
    shading_.kk = radiance_scale(s);
    shading_.amb = float(s.lighting.ambient);
    shading_.dif = float(s.lighting.diffuse);
    shading_.fill = float(s.lighting.fill);
    shading_.spec = float(s.lighting.ball_specular);
    shading_.shin = float(s.lighting.ball_shininess);
  }

  // The pixels to draw: the primitives' rectangles, only where the PSF will read (the
  // whole frame unless a region is drawn); empty when x0 > x1 or y0 > y1.
  Eigen::Vector4i rect(const Buffers& b) const {
    Eigen::Vector4i all(b.w, b.h, -1, -1);
    for (const auto& r : rects_) {
      if (r[0] > r[2]) continue;
      cover(&all, r);
    }
    return Eigen::Vector4i(std::max(all[0], b.psf[0]), std::max(all[1], b.psf[1]),
                           std::min(all[2], b.psf[2]), std::min(all[3], b.psf[3]));
  }

  void draw(const Eigen::Vector4i& all, Buffers* b, NearResult* res) const {
    std::vector<int> row_cands;
    for (int y = all[1]; y <= all[3]; ++y) {
      row_cands.clear();
      for (int i = 0; i < np_; ++i) {
        const auto& r = rects_[size_t(i)];
        if (r[0] <= r[2] && y >= r[1] && y <= r[3]) row_cands.push_back(i);
      }
      if (row_cands.empty()) continue;
      for (int x = all[0]; x <= all[2]; ++x)
        draw_pixel(x, y, row_cands, b, res);
    }
  }

 private:
  // Primitives whose rectangle holds (x, y), at most 64; `hull`: one of them is not a
  // ball; `edge`: (x, y) lies near a ball's silhouette at the first or last sub-frame, or
  // the ball covers it at one and not the other.
  struct Candidates {
    int index[64];
    int n = 0;
    bool hull = false, edge = false;
  };

  void pose_subframe(const Scene& s, int k, double tau, double band) {
    const Eigen::Isometry3d wc = pose_at(s.world_from_camera, s.camera_twist, tau);
    const Eigen::Isometry3d wl = pose_at(s.world_from_leader, s.leader_twist, tau);
    const Eigen::Isometry3d cl = wc.inverse() * wl;  // camera_from_leader
    shading_.light[k] =
        (wc.linear().transpose() * s.lighting.to_light_world.normalized()).cast<float>();
    shading_.fill_light[k] =
        (wc.linear().transpose() * s.lighting.fill_to_light_world.normalized()).cast<float>();
    const Eigen::Matrix3d lc = cl.linear().transpose();  // leader_from_camera rotation
    const Eigen::Vector3d cam_in_leader = -(lc * cl.translation());
    for (int i = 0; i < np_; ++i) {
      const Prim& p = prims_[size_t(i)];
      Posed& q = posed_[size_t(i)][size_t(k)];
      const Eigen::Vector3d cc = cl * p.centre;
      if (k == 0 || k == n_sub_ - 1 || k == n_sub_ / 2) {
        Eigen::Vector4i q2;
        if (prim_rect(s.camera, cl, p, &q2)) cover(&rects_[size_t(i)], q2);
      }
      if (p.kind == Kind::Ball) {
        pose_ball(p, cc, band, &q);
      } else {
        pose_hull(p, cl, lc, cam_in_leader, &q);
      }
    }
  }

  void candidates(int x, const Vec3f& b0, const std::vector<int>& row_cands, Candidates* c) const {
    for (int i : row_cands) {
      const auto& r = rects_[size_t(i)];
      if (x < r[0] || x > r[2] || c->n >= 64) continue;
      c->index[c->n++] = i;
      if (prims_[size_t(i)].kind != Kind::Ball) {
        c->hull = true;
        continue;
      }
      const Posed& q0 = posed_[size_t(i)][0];
      const Posed& q1 = posed_[size_t(i)][size_t(n_sub_ - 1)];
      const float d0 = b0.dot(q0.chat), d1 = b0.dot(q1.chat);
      if ((d0 > q0.cos_lo && d0 < q0.cos_hi) || (d1 > q1.cos_lo && d1 < q1.cos_hi) ||
          ((d0 > q0.cos_in) != (d1 > q1.cos_in))) {
        c->edge = true;
      }
    }
  }

  // The distinct sample bearings of pixel (x, y) into `ray`, and their count: a g x g grid
  // near a ball's edge, the 2x2 pattern on the hull over several sub-frames, else the centre.
  int sample_rays(int x, int y, const Vec3f& b0, const Candidates& c, const Buffers& b,
                  Vec3f* ray) const {
    if (c.edge) {
      for (int j = 0; j < layout_.per_sub; ++j) {
        const auto& o = layout_.off_edge[size_t(j)];
        ray[j] = b.bearing_at(x, y, o[0], o[1]);
      }
      return layout_.per_sub;
    }
    if (c.hull && n_sub_ > 1) {
      const int rays = std::min(4, n_sub_);
      for (int j = 0; j < rays; ++j)
        ray[j] = b.bearing_at(x, y, SampleLayout::kOff4[j][0], SampleLayout::kOff4[j][1]);
      return rays;
    }
    ray[0] = b0;
    return 1;
  }

  void draw_pixel(int x, int y, const std::vector<int>& row_cands, Buffers* b,
                  NearResult* res) const {
    const float* bp = b->bearing_px(x, y);
    const Vec3f b0(bp[0], bp[1], bp[2]);
    Candidates c;
    candidates(x, b0, row_cands, &c);
    if (c.n == 0) return;
    // Supersampling only where it matters: 16 samples near a ball's silhouette; the hull
    // gets one sample per sub-frame (spread over the pixel when there are several).
    const int n = c.edge ? layout_.n_edge : n_sub_;
    const size_t pix = size_t(y) * size_t(b->w) + size_t(x);
    const Vec3f far(b->plane[0][pix], b->plane[1][pix], b->plane[2][pix]);
    Vec3f acc = Vec3f::Zero();
    const float wgt = 1.0f / float(n);
    // The pixel's sample bearings, each computed once: sample k uses ray[k % rays].
    Vec3f ray[16];
    const int rays = sample_rays(x, y, b0, c, *b, ray);
    for (int k = 0; k < n; ++k) {
      const int t = c.edge ? k / layout_.per_sub : k;
      acc += sample(c, ray[k % rays], t, wgt, far, res);
    }
    acc *= wgt;
    for (int ch = 0; ch < 3; ++ch)
      b->plane[size_t(ch)][pix] = acc[ch];
  }

  // The radiance along `bd` at sub-frame t: the nearest candidate shaded, or the far
  // field. Counts the balls' hits and, where no other ball or the hull is in front, their
  // visibility (weight `wgt`).
  Vec3f sample(const Candidates& c, const Vec3f& bd, int t, float wgt, const Vec3f& far,
               NearResult* res) const {
    float best = 1e30f, best_solid = 1e30f;  // nearest of all; of all but the mast rods
    int win = -1, win_solid = -1;
    float win_aux = 0;
    for (int ci = 0; ci < c.n; ++ci) {
      const int i = c.index[ci];
      const Prim& p = prims_[size_t(i)];
      float tt;
      if (!intersect(p, posed_[size_t(i)][size_t(t)], bd, &tt)) continue;
      if (p.kind == Kind::Ball) res->hit[size_t(p.ball)] += wgt;
      if (tt < best) {
        best = tt;
        win = i;
        win_aux = tt;
      }
      if (!p.mast && tt < best_solid) {
        best_solid = tt;
        win_solid = i;
      }
    }
    // Visibility: a ball behind its own mast rod counts as seen (the rod is part of the
    // marker); behind another ball or the hull it does not.
    if (win_solid >= 0 && prims_[size_t(win_solid)].kind == Kind::Ball) {
      res->front[size_t(prims_[size_t(win_solid)].ball)] += wgt;
    }
    if (win < 0) return far;
    return shade(shading_, prims_[size_t(win)], posed_[size_t(win)][size_t(t)], bd, win_aux, t);
  }

  const std::vector<Prim>& prims_;
  int n_sub_, np_;
  std::vector<std::array<Posed, kMaxSub>> posed_;
  std::vector<Eigen::Vector4i> rects_;
  SampleLayout layout_;
  Shading shading_;
};

}  // namespace

Eigen::Vector4i leader_rect(const Scene& s) {
  Eigen::Vector4i r(s.camera.intrinsics().width, s.camera.intrinsics().height, -1, -1);
  const Eigen::Isometry3d cl = s.world_from_camera.inverse() * s.world_from_leader;
  for (const Prim& p : leader_prims(s)) {
    Eigen::Vector4i q;
    if (!prim_rect(s.camera, cl, p, &q)) continue;
    cover(&r, q);
  }
  return r;
}

NearResult render_leader(const Scene& s, const std::vector<double>& tau, Buffers* b) {
  NearResult res;
  const std::vector<Prim> prims = leader_prims(s);
  if (prims.empty()) return res;
  const LeaderPass pass(s, prims, tau, *b);
  const Eigen::Vector4i all = pass.rect(*b);
  if (all[0] > all[2] || all[1] > all[3]) return res;
  res.rect = all;
  pass.draw(all, b, &res);
  return res;
}

}  // namespace tandem::render::detail
