// The ball-marker detector (docs/vision.md). Works on the 2x2-pixel cell lattice: a cell
// is one Bayer quad (R, (G1+G2)/2, B) or two YUYV pixel pairs (Y, U, V), classified by
// the colour LUT. A sparse grid of probes (every grid_step_px) seeds 4-connected flood
// fills; regions are filtered by border contact, bbox size, aspect and fill ratio (holes
// filled), then measured: the colour is projected onto the line from the background to
// the region colour, and each row and column gives two sub-pixel edges at its local
// half level. Their chord midpoints give the centre; the edge points, with their second
// moments made isotropic, go through the RHT circle test. The largest three round
// regions that are consistent with one rigid pattern (size and spread) are reported. All buffers
// are allocated by the constructor: detect() and track() do not touch the heap.
#pragma once

#include <stdint.h>

#include <optional>
#include <vector>

#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detection.hpp"
#include "tandem/vision/known_radius_circle.hpp"
#include "tandem/vision/pattern_scale.hpp"
#include "tandem/vision/pixel_format.hpp"
#include "tandem/vision/rht.hpp"
#include "tandem/vision/white_balance.hpp"

namespace tandem::vision {

namespace detail {
// The mean colour of the cells between two members of a triple against the line from
// their background (0) to their colour (1): how far along it, and how far off it (units of
// the line's length; member_gap.hpp).
struct GapColour {
  float along, off;
};
// The probe loop's first, cheap test on raw R and B, a superset of the exact (R, B) pre-test
// at the frame's gains (cells.hpp probe_filter): R >= r_min and B * k <= 32 R, in 16-bit
// lanes (k <= 128: no product overflows).
struct ProbeFilter {
  int16_t r_min = 0;
  int16_t k = 0;  // 0..128 (0: every R >= r_min passes)
};
}  // namespace detail

enum class SubpixelMethod : uint8_t {
  Chords,    // midpoints of rows/columns between local half-level edge crossings
  Centroid,  // centroid of the colour-projection weights clamped to [0, 1]
};

struct DetectorConfig {
  int grid_step_px = 4;        // probe spacing, even; 4 px = every second cell
  int min_bbox_px = 4;         // smallest bbox side (a 40 mm ball is 6 px at 4 m)
  int min_area_px = 16;        // smallest region (holes filled): 4 cells
  double min_radius_px = 2.5;  // smallest measured radius: a ball at 4.8 m (f = 600 px)
  int max_bbox_px = 100;       // largest bbox side (a ball is 80 px at 0.3 m)
  double max_aspect = 1.5;     // long / short bbox side (+ 2 px), and of the edge moments
  // A small region whose bbox fails max_aspect but not half_disc_max_aspect (+ 2 px), its
  // short side at most half_disc_max_px, may be half a small ball (a lit cap, or one cut by
  // a rotor guard): it goes on as an elongated one, which only the partial circle and cap
  // tests can take (docs/vision.md §1.4). 0 px: off.
  double half_disc_max_aspect = 2.0;  // a half disc's bbox is 2 : 1
  int half_disc_max_px = 8;
  double min_fill = 0.5;       // region cells / bbox cells (a disc: pi/4)
  double max_fill = 0.95;      // only checked when both sides >= fill_check_min_px
  int fill_check_min_px = 16;  // smaller blobs are too coarse on the cell lattice
  bool reject_border = true;   // a ball cut by the image edge has a biased centre
  // min_fill below fill_check_min_px: a disc 4 cells across whose bbox a ragged rim grew by
  // one cell fills (pi/4) 16/25 = 0.50 of it; such far balls filled 0.44-0.48 on the grid.
  double min_fill_small = 0.4;
  // Edge points a region needs to be measured: one per row and column of its bbox (cells),
  // a whole ball's contour giving two. A large near ball whose shaded half has no edge step
  // gives fewer: 0.8 of that suffices from large_edges_px across (balls of 14-39 px at
  // 3000 K and -1 EV had 0.8-1.0 of it on the scenario grid; smaller regions keep 1.0, as
  // clutter pieces of 10-13 px then made false-positive triples).
  double large_edges_fraction = 0.8;
  int large_edges_px = 24;
  // A probe in the grow box (not the seed box) looks at the other cells of its block (the
  // grid_step_px square it stands for) for a seed: a far dim ball's seed-coloured core can
  // be 2 x 2 cells and fall between the probes, while its grow-coloured disc cannot. Such a
  // region (no probe of the seed box in it) must be a clean circle (not ragged, §1.6) and
  // at most grow_block_max_px: a ball larger than that whose seed-coloured part misses
  // every probe is mostly outside the seed box (16 px: r 8 px, nearer than 1.5 m).
  bool seed_in_grow_block = true;
  int grow_block_max_px = 16;
  // Smallest distance between a region's mean colour and its background ring's (the
  // colour projection's scale: 2R, G1 + G2, 2B, so 0..510 per channel); below it there is
  // nothing to measure edges with, or it is noise in a dim patch of a similar colour. The
  // noise itself is min_contrast_to_noise's: far balls at -1 EV had 12-16 here at 3-10
  // times their ring's noise (16 until then; at 8, noise-speck triples come back).
  double min_contrast = 12.0;
  // The same contrast over the background ring's standard deviation along it (sensor
  // noise at the frame's gain, and texture): a speck of noise in a large dim object of a
  // similar colour stands 0.8-1.2 of it out, a ball 1.6 and more (scenario grid). 0: off.
  double min_contrast_to_noise = 1.4;
  // At least one member of a triple stands out this far (contrast to noise, as above):
  // under one light at least one ball is well lit, while three specks at the noise
  // level are fragments of one dim red-brown or pink object (a clutter disc or rod the
  // grow box broke into pieces; their best member 1.9-3.3 on the scenario grid). 0: off.
  double min_best_contrast_to_noise = 3.5;
  // Half the edge points on the circle and 0.1 of the votes (RhtConfig's 0.75 / 0.3 are
  // for clean contours): a dim, noisy or blurred ball's shaded side gives ragged edges
  // (0.50-0.75 inliers, 0.12-0.40 votes on the scenario grid: a 4-8 px ball's 15-30 edge
  // points against a 1 px band, under up to 6 px of blur). The pattern tests below
  // (triangle, scale, pair gap) and the contrast tests keep the clutter out instead.
  RhtConfig rht = [] {
    RhtConfig c;
    c.min_inlier_fraction = 0.50;
    c.min_vote_fraction = 0.1;
    return c;
  }();
  // A region that fails `rht`, or passes it with fewer than whole_inlier_fraction of its
  // points on the circle, gets a second test as a partly hidden ball (a rotor guard across
  // 10-30 % of it): a circle through at least 0.6 of its raw edge points, at least
  // partial_min_radius_px (round there with whole_inlier_fraction: a whole ball after
  // all); at most one partial member per triple. min_inlier_fraction 0: off.
  double whole_inlier_fraction = 0.70;
  double whole_vote_fraction = 0.3;  // with whole_inlier_fraction: round without doubt
  RhtConfig partial_rht = [] {
    RhtConfig c;
    c.min_inlier_fraction = 0.6;
    return c;
  }();
  double partial_min_radius_px = 4.0;
  // A region whose edge points fail the aspect test (a ball cut along a chord is long) may
  // still pass as a partial ball or a cap.
  bool elongated_partial = true;
  double partial_max_outside = 0.10;  // of the edge points outside its circle (a cut is inside)
  // A region of at least partial_min_radius_px that fails every circle test is a cap
  // candidate (a lit cap or crescent: the shaded side is darker than the colour model):
  // partial and ragged, in a triple only if at least cap_min_fraction of its edge points
  // lie on the circle of the radius its partners imply, at most cap_max_outside outside
  // it (docs/vision.md §1.7). 0: off.
  // A crescent's outer half circle against its terminator's half ellipse: 0.5-0.6 of its
  // points on the circle, less when a ragged terminator or the blurred rim adds points
  // (0.41-0.54 for true caps on the scenario grid that 0.55, the limit before, missed; the
  // chord, outside and triple tests keep clutter out).
  double cap_min_fraction = 0.40;
  double cap_min_chord = 0.8;  // its longest chord / 2 >= this times that radius
  // Not a cut ball's 10 %: a cap's blurred rim can run past the circle of its partners'
  // radius, the more so when they are measured short (20-25 % of the points outside on
  // tuning frames; 0.10 lost 36 of 34 000 of them, 0.40 no pattern-free frame more, and
  // 0.40 to 1.0 gave the same).
  double cap_max_outside = 0.40;
  // Bayer frames: the colour look-up sees R and B scaled by the frame's grey world
  // (white_balance.hpp); the LUT is in that balanced space.
  WhiteBalanceConfig white_balance;
  // The three balls are one rigid pattern: about the same size (the middle one is 10 cm
  // nearer) and, whatever the distance, no farther apart than the pattern's largest ball
  // separation over the ball radius (0.22 m / 0.02 m = 11 for the paper's triangle) times
  // the mean image radius. The largest triple of round regions (by area, among the eight
  // largest) that is consistent in both is chosen; if none is, the three largest are
  // reported with status TooFew. 0 disables a test.
  double max_radius_ratio = 1.6;
  double max_spread_radii = 14.0;  // 11 plus margin for lens distortion and noise
  // The shape of the triangle (docs/vision.md §1.7): the two farthest apart are the outer
  // balls (22 cm apart: 11 radii head-on, 5.5 at 60 deg of relative yaw); the third, 10 cm
  // nearer the camera, lies between them along their line (0.5 head-on, 0.1-0.9 up to
  // 40 deg of yaw) and at most 0.35 of their distance off it (the 10 cm seen from 50 deg
  // above). Random clutter triples and fragments of one object rarely fit. 0 disables.
  double min_spread_radii = 5.5;
  double middle_span_min = 0.1;     // along the outer pair's line, 0..1 (and 1 - this)
  double max_middle_offset = 0.35;  // off it, times the outer distance
  // The triangle and the balls' size together (pattern_scale.hpp): the ball radius the
  // triangle's image implies under weak perspective and the members' mean measured radius
  // differ by at most this factor (true triples on the scenario grid: 0.79-1.27; 0: off).
  double max_scale_ratio = 1.5;
  PatternShape pattern;
  // The camera's focal length (px; the pipeline sets it from its camera model): the
  // middle ball, pattern.offset_radii radii nearer, looks larger by 1 / (1 - r /
  // (f / offset_radii)) than outer balls of r px (expected_radius).
  double focal_length_px = 600.0;
  // Two members' centres at least this times the sum of their radii apart: two balls
  // whose discs overlapped would be one region (true triples on the grid: >= 2.06).
  double min_pair_gap = 1.0;
  // Between the middle member and each outer one there is background: two pieces of one
  // clutter rod have the rod there. The mean colour of the cells on the segment between
  // their rims (gap_margin_px inside each: the blurred rim; one per cell, at most 16),
  // against the line from the members' background rings (0) to their colour (1): a pair
  // is one object if it lies more than max_gap_fill along that line and at most
  // max_gap_off off it (rod pieces among the scenario grid's false positives: 1.03-1.67
  // along, <= 0.25 off; true pairs <= 0.30 along; a red or pink strip behind a true pair
  // lies off it). max_gap_fill 0: off.
  double max_gap_fill = 0.6;
  double max_gap_off = 0.5;
  double gap_margin_px = 1.0;
  // Largest difference between the members' mean colours, each channel as a share of
  // the three channels' sum (0: off). Three identical balls under one light share a
  // chromaticity (true triples on the grid: p99.9 0.043, max 0.062 in 33 712); a clutter
  // sphere of another red or brown beside two balls often differs more (0.07-0.18).
  double max_colour_difference = 0.08;
  double ambiguity_area_ratio = 0.5;  // another round region >= ratio * the smallest chosen
                                      // one that could stand in for one of them -> ambiguous
  SubpixelMethod subpixel = SubpixelMethod::Chords;
  // The chords' centre moved onto the circle of the measured radius through the
  // contour's outer arc (a shaded ball's lit cap; docs/vision.md §1.5).
  bool outer_arc_centre = true;
  double arc_min_shift_px = 0.75;  // smaller corrections are left out (the fit's own noise)
  double arc_max_radius_px = 6.0;  // larger clean balls keep the chords' centre
  // A member of the chosen triple whose radius is below this times the one its partners
  // imply is refitted to its outer arc with that radius (a lit cap, a guarded ball). 0: off.
  double member_refit_ratio = 0.95;
  // A whole member whose longest chord is at most this (px, a radius) is moved away from
  // the light until its lit arc lies on the circle that radius implies (a shaded ball's
  // region ends at the terminator; shade_shift). 0: off.
  double shade_max_radius_px = 8.0;
  // Tracking: search a window of +-(track_radius_scale * radius + track_margin_px)
  // around each previous marker, then fall back to the full scan.
  double track_radius_scale = 2.0;
  int track_margin_px = 12;
  int max_regions = 256;  // round candidates kept per frame
};

class Detector {
 public:
  // Frames must be width x height (even). Allocates every buffer.
  Detector(int width, int height, const ColorLut& lut, const DetectorConfig& config = {});

  // Full-frame scan.
  const Detection& detect(const ImageView& frame);
  // Search near `previous` first; full scan if that finds fewer than three round regions.
  // `previous` may be the result of the last call (it is copied first).
  const Detection& track(const ImageView& frame, const Detection& previous);

  const DetectorConfig& config() const { return cfg_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Region {
    int16_t x0, y0, x1, y1;  // cells, inclusive
    int32_t cells;           // member cells
    int32_t solid;           // cells between each row's extremes (holes filled)
    uint32_t sum[3];         // colour sums over the member cells (native space of the format)
    bool border;
    bool from_block;                // no probe in the seed box: seeded by seed_block
    float cx_px, cy_px, radius_px;  // sub-pixel measurement
    float roundness, votes;         // RHT
    bool partial;                   // round only as a partly hidden circle
    bool ragged;                    // round only by `rht`'s loose thresholds, or a cap
    bool cap;                       // no circle test passed: a lit cap if a triple confirms it
    bool one_sided;                 // the rows or the columns have no chord (cut along a line)
    bool half_disc;                 // bbox too long for a whole ball (passes_shape)
    float long_chord_px;            // the longest row or column chord / 2 (a radius)
    float ring_spread;              // background ring's spread along the contrast (1 = contrast)
    float bg[3];                    // background ring's mean colour (native space, as sum)
    int16_t n_arc;                  // raw edge points kept in arc_points_ (its slot)
    float lit_dx, lit_dy;           // towards its higher edge steps (its lit side)
    float sample_dx, sample_dy;     // where its projection samples a cell, from its centre (px)
  };
  static constexpr int kArcPoints = 64;

  struct Flood {  // the flood fill's working state (fill, grow_span)
    uint16_t* marks;
    uint32_t* stack;
    int sp;
    uint32_t classified;
    uint16_t tag, fg, bg, seen;  // this frame's tag, and the tag with each state
  };
  struct Growth {  // a region while it is grown: bbox (cells), members, colour sums
    int x0, y0, x1, y1;
    int32_t cells = 0;
    uint32_t sum[3] = {0, 0, 0};
    bool border = false;
  };
  struct Window {  // cells measured around a region: bbox plus 3 cells, clipped; w x h
    int x0, y0, x1, y1, w, h;
  };

  // Per frame: scan the probe grid (near the previous markers first), grow, evaluate and
  // measure each region found, then choose the three (finish).
  bool begin_frame(const ImageView& frame);
  void next_tag();
  bool apply_gains(const std::optional<WhiteBalanceGains>& estimate);
  template <class Cells>
  void scan_windows(const Cells& cells, const uint8_t* lut, const Marker* prev, int n_prev);
  void scan_frame(const ImageView& frame);
  template <class Cells>
  void scan(const Cells& cells, const uint8_t* lut, int qx0, int qx1, int qy0, int qy1, bool cold,
            GreyWorld* grey);
  void update_probe_filter();
  template <class Cells>
  void fetch_rows(const Cells& cells, int qx0, int qx1, int qy0, int qy1, bool prefetch);
  // Growing one region.
  // block_seed: seeded by seed_block from a grow-box probe's block, not by a probe.
  template <class Cells>
  void fill(const Cells& cells, const uint8_t* lut, int sx, int sy, bool block_seed);
  template <class Cells>
  void seed_block(const Cells& cells, const uint8_t* lut, int qx, int qy);
  template <class Cells>
  bool probe_seeds(const Cells& cells, const uint8_t* lut, const Region& r) const;
  uint32_t next_serial();
  void note_row(int y, int xl, int xr, uint32_t serial);
  void note_column(int x, int y, uint32_t serial);
  template <class Cells>
  bool joins(const Cells& cells, const uint8_t* lut, Flood& f, uint16_t* mrow, int x, int y);
  template <class Cells>
  void grow_span(const Cells& cells, const uint8_t* lut, Flood& f, Growth& g, int x, int y,
                 uint32_t serial);
  template <class Cells>
  void seed_row(const Cells& cells, const uint8_t* lut, Flood& f, int xl, int xr, int y);
  // Filtering and measuring it.
  template <class Cells>
  void evaluate(const Cells& cells, const uint8_t* lut, Region& r);
  bool passes_shape(Region& r);
  bool round_enough(Region& r, int n_points);
  RhtResult partial_circle(Region& r, int n_points, uint32_t seed, bool elongated);
  bool second_chance(const Region& r) const;
  bool arc_centre(const Region& r) const;
  static void radius_range(const Region* const t[3], float* rmin, float* rmax);
  bool outliers_inside(const EdgePoint* pts, int n, const RhtResult& circle) const;
  template <class Cells>
  bool measure(const Cells& cells, const uint8_t* lut, Region& r, int* n_points);
  template <class Cells>
  bool project(const Cells& cells, const uint8_t* lut, Region& r, const Window& win);
  static float ring_spread(const int64_t sum[3], const int64_t sum2[6], int n, const float d[3],
                           float dd);
  void line_edges_of(Region& r, const Window& win, float* max_row, float* max_col);
  int chord_centre(Region& r, const Window& win, float max_row, float max_col);
  bool enough_edges(const Region& r, int n_points) const;
  int one_sided_centre(Region& r, int n_points, float max_row, float max_col);
  void outer_arc_centre(Region& r, const EdgePoint* pts, int n_points, float r_px);
  void keep_arc(Region& r, int n_points);
  void refit_small_members(const int pick[3]);
  static int middle_member(const Region* const t[3]);
  float expected_radius(const Region* const t[3], int i, int m) const;
  float nearer_radius(float r_px) const;
  float farther_radius(float r_px) const;
  float offset_scale_px() const;
  bool similar_radii(const Region* const t[3], int m) const;
  float triangle_radius(const Region* const t[3], int m) const;
  void shade_shift(Region& g, float r_px, float ux, float uy) const;
  KnownRadiusFit arc_fit(const Region& g, float r_px) const;
  bool confirm_cap(const Region* t[3], Region* fixed, int* m) const;
  void centroid_centre(Region& r, const Window& win);
  // Choosing the three markers among the round regions.
  void finish();
  void rank_regions(int n, int top);
  const Region& ranked(int i) const;
  bool consistent(int i, int j, int k) const;
  bool plausible_triangle(const Region* const t[3], int mi, float rmean) const;
  bool plausible_scale(const Region* a, const Region* b, const Region* m, float rmean) const;
  bool similar_colour(const Region* const t[3]) const;
  int64_t triple_score(int i, int j, int k) const;
  bool stands_out(const Region* const t[3]) const;
  detail::GapColour gap_colour(const Region& a, const Region& b) const;
  bool apart(const Region* const t[3], int m) const;
  bool pick_triple(int top, int pick[3]) const;
  int32_t report_markers(const int pick[3], int count);
  bool is_ambiguous(int top, const int pick[3], int32_t smallest) const;

  DetectorConfig cfg_;
  int width_, height_, cw_, ch_, step_;
  ColorLut lut_rgb_, lut_yuv_;
  std::vector<uint8_t> pre_rb_;                // (R bin, B bin) -> some G bin is in the LUT
  BalancedBins bins_{};                        // this frame's white balance as bin tables
  detail::ProbeFilter probe_filter_;           // the probe loop's vector pre-filter for bins_
  WhiteBalanceGains probe_gains_{0.0f, 0.0f};  // the gains it was built for
  std::vector<uint16_t> marks_;                // per cell: frame tag << 2 | state
  uint16_t tag_ = 0;                           // this frame's tag << 2
  std::vector<uint32_t> stack_;
  // Per row / column of the region being grown: extreme cells, valid where *_seen_ ==
  // serial_. They give the outer contour (holes left out) in a canonical order.
  std::vector<int16_t> row_lo_, row_hi_, col_lo_, col_hi_;
  std::vector<uint32_t> row_seen_, col_seen_;
  uint32_t serial_ = 0;
  std::vector<float> scratch_;         // colour projection around one region
  std::vector<float> line_;            // one column of it
  std::vector<float> lo_, hi_;         // edge positions per row / column (cells)
  std::vector<EdgePoint> points_;      // sub-pixel edge points (px)
  std::vector<EdgePoint> raw_points_;  // the same before the moment normalisation
  std::vector<Region> regions_;        // round candidates
  int n_regions_ = 0;
  std::vector<int> order_;
  std::vector<EdgePoint> arc_points_;  // per region slot: kArcPoints raw edge points
  Detection result_;
  ImageView frame_{};              // this frame, for the triple tests' cell reads (apart)
  volatile uint32_t touched_ = 0;  // sink of fetch_rows()' loads
};

}  // namespace tandem::vision
