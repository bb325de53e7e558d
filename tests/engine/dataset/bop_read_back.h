// Reads a BOP dataset back the way bop_toolkit does (inout.load_scene_camera / load_scene_gt /
// load_depth / load_ply, misc.calc_2d_bbox), with stb_image as the PNG decoder, and an
// independent reference renderer: rays through the pixel centres (OpenCV's convention) against
// the model's triangles transformed by cam_R_m2c / cam_t_m2c. Test support for
// bop_dataset_writer_test and the `vtr dataset --format bop` integration test.
#pragma once

#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace vtr::bop_test {

/// The whole file ("" when missing).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A JSON file (null when missing or unreadable).
inline nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(read_text(path), nullptr, false);
}

/// A decoded PNG: 8-bit or 16-bit samples widened to uint16.
struct Png {
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  std::vector<std::uint16_t> v;  ///< width * height * channels
  std::uint16_t at(int row, int col, int channel = 0) const {
    return v[(static_cast<std::size_t>(row) * width + col) * channels + channel];
  }
};

/// Loads a PNG with stb_image keeping its bit depth (as imageio does for bop_toolkit).
inline Png load_png(const std::string& path) {
  Png png;
  const bool sixteen = stbi_is_16_bit(path.c_str()) != 0;
  png.bit_depth = sixteen ? 16 : 8;
  if (sixteen) {
    stbi_us* p = stbi_load_16(path.c_str(), &png.width, &png.height, &png.channels, 0);
    if (p == nullptr) return {};
    png.v.assign(p, p + static_cast<std::size_t>(png.width) * png.height * png.channels);
    stbi_image_free(p);
  } else {
    stbi_uc* p = stbi_load(path.c_str(), &png.width, &png.height, &png.channels, 0);
    if (p == nullptr) return {};
    png.v.assign(p, p + static_cast<std::size_t>(png.width) * png.height * png.channels);
    stbi_image_free(p);
  }
  return png;
}

/// A PLY model as bop_toolkit's inout.load_ply reads it: vertices (x, y, z) and triangles.
struct Ply {
  std::vector<Eigen::Vector3d> pts;  ///< mm
  std::vector<Eigen::Vector3d> normals;
  std::vector<std::array<int, 3>> faces;
  bool ok = false;
};

/// ASCII PLY with vertex properties x y z (and optional others) and `property list uchar int
/// vertex_indices` triangle faces.
inline Ply load_ply(const std::string& path) {
  Ply ply;
  std::istringstream in(read_text(path));
  std::string line;
  std::size_t n_pts = 0, n_faces = 0;
  std::vector<std::string> props;
  bool in_vertex = false, ascii = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w == "format") {
      std::string kind;
      words >> kind;
      ascii = kind == "ascii";
    } else if (w == "element") {
      std::string what;
      std::size_t n = 0;
      words >> what >> n;
      in_vertex = what == "vertex";
      if (what == "vertex") n_pts = n;
      if (what == "face") n_faces = n;
    } else if (w == "property" && in_vertex) {
      std::string type, name;
      words >> type >> name;
      props.push_back(name);
    } else if (w == "end_header") {
      break;
    }
  }
  if (!ascii) return ply;
  const auto index_of = [&props](const std::string& name) {
    return static_cast<int>(std::find(props.begin(), props.end(), name) - props.begin());
  };
  const int ix = index_of("x"), iy = index_of("y"), iz = index_of("z"), inx = index_of("nx");
  for (std::size_t i = 0; i < n_pts && std::getline(in, line); ++i) {
    std::istringstream words(line);
    std::vector<double> v(props.size());
    for (double& x : v) words >> x;
    ply.pts.emplace_back(v[ix], v[iy], v[iz]);
    if (inx + 2 < static_cast<int>(v.size()))
      ply.normals.emplace_back(v[inx], v[inx + 1], v[inx + 2]);
  }
  for (std::size_t i = 0; i < n_faces && std::getline(in, line); ++i) {
    std::istringstream words(line);
    int n = 0;
    std::array<int, 3> f{};
    words >> n >> f[0] >> f[1] >> f[2];
    if (n != 3) return ply;
    ply.faces.push_back(f);
  }
  ply.ok = ply.pts.size() == n_pts && ply.faces.size() == n_faces && n_pts > 0;
  return ply;
}

/// K, R (row-major 9) and t as Eigen.
inline Eigen::Matrix3d mat3(const nlohmann::json& rowmajor) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = rowmajor.at(3 * r + c).get<double>();
  return m;
}
inline Eigen::Vector3d vec3(const nlohmann::json& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

/// Distance from p to triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
inline double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// Nearest z (mm) at which rays through pixel centres hit the model posed by R, t (mm), over a
/// canvas of `margin` image sizes around the image (0: the image only); 0 = no hit. The canvas
/// is (1 + 2 margin) width x (1 + 2 margin) height, the image at (margin width, margin height).
struct RayDepth {
  int width = 0, height = 0, margin = 0;
  std::vector<double> z;               ///< canvas, row-major
  double at(int row, int col) const {  ///< image coordinates
    return z[static_cast<std::size_t>(row + margin * height) * ((1 + 2 * margin) * width) +
             (col + margin * width)];
  }
};

inline RayDepth ray_depth(const Ply& model, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                          const Eigen::Matrix3d& K, int width, int height, int margin) {
  RayDepth out;
  out.width = width, out.height = height, out.margin = margin;
  const int cw = (1 + 2 * margin) * width, ch = (1 + 2 * margin) * height;
  out.z.assign(static_cast<std::size_t>(cw) * ch, 0.0);
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::Vector3d& v : model.pts) p.push_back(R * v + t);
  for (const auto& f : model.faces) {
    const Eigen::Vector3d& a = p[f[0]];
    const Eigen::Vector3d& b = p[f[1]];
    const Eigen::Vector3d& c = p[f[2]];
    int u0 = -margin * width, u1 = (1 + margin) * width - 1;
    int v0 = -margin * height, v1 = (1 + margin) * height - 1;
    if (a.z() > 0 && b.z() > 0 && c.z() > 0) {  // bound the triangle's pixels
      double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
      for (const Eigen::Vector3d* q : {&a, &b, &c}) {
        const Eigen::Vector3d uv = K * (*q / q->z());
        umin = std::min(umin, uv.x()), umax = std::max(umax, uv.x());
        vmin = std::min(vmin, uv.y()), vmax = std::max(vmax, uv.y());
      }
      u0 = std::max(u0, static_cast<int>(std::floor(std::max(umin, -1e9))) - 1);
      u1 = std::min(u1, static_cast<int>(std::ceil(std::min(umax, 1e9))) + 1);
      v0 = std::max(v0, static_cast<int>(std::floor(std::max(vmin, -1e9))) - 1);
      v1 = std::min(v1, static_cast<int>(std::ceil(std::min(vmax, 1e9))) + 1);
    }
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        // Moller-Trumbore with the ray o = 0, d = K^-1 (u, v, 1) (d.z = 1, so t = z).
        const Eigen::Vector3d d((u - K(0, 2) - K(0, 1) * (v - K(1, 2)) / K(1, 1)) / K(0, 0),
                                (v - K(1, 2)) / K(1, 1), 1.0);
        const Eigen::Vector3d pv = d.cross(e2);
        const double det = e1.dot(pv);
        if (std::abs(det) < 1e-12) continue;
        const Eigen::Vector3d tv = -a;
        const double bu = tv.dot(pv) / det;
        if (bu < 0 || bu > 1) continue;
        const Eigen::Vector3d qv = tv.cross(e1);
        const double bv = d.dot(qv) / det;
        if (bv < 0 || bu + bv > 1) continue;
        const double z = e2.dot(qv) / det;
        if (!(z > 0)) continue;
        double& cell =
            out.z[static_cast<std::size_t>(v + margin * height) * cw + (u + margin * width)];
        if (cell == 0 || z < cell) cell = z;
      }
    }
  }
  return out;
}

/// bop_toolkit's misc.calc_2d_bbox of a mask's nonzero pixels: [x, y, max - min, max - min].
inline std::array<int, 4> calc_2d_bbox(const std::vector<std::pair<int, int>>& xy) {
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  for (const auto& [x, y] : xy)
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  return {x0, y0, x1 - x0, y1 - y0};
}

/// Agreement figures of one GT of one image.
struct GtAgreement {
  std::size_t visib_pixels = 0;      ///< mask_visib pixels with depth
  double median_surface_mm = 0.0;    ///< median distance of back-projected points to the model
  double p95_surface_mm = 0.0;       ///< its 95th percentile
  double max_depth_vs_ray_mm = 0.0;  ///< largest |depth png - ray z| over visible pixels
  double median_depth_vs_ray_mm = 0.0;
  double mask_visib_iou = 0.0;        ///< mask_visib vs the rays' visible model (depth test, 15 mm)
  double mask_iou = 0.0;              ///< mask vs the rays' silhouette
  std::size_t ray_canvas_pixels = 0;  ///< ray silhouette pixels in the 3x canvas
  std::array<int, 4> ray_bbox_obj{-1, -1, -1, -1};  ///< their calc_2d_bbox
};

inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * v.size())))];
}

/// Back-projects the depth (mm) at mask_visib's pixels with K and compares the points to the
/// model posed by R, t; compares mask_visib and mask with the ray-cast model.
inline GtAgreement agreement(const Ply& model, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                             const Eigen::Matrix3d& K, const std::vector<double>& depth_mm,
                             const Png& mask_visib, const Png& mask) {
  GtAgreement g;
  const int width = mask_visib.width, height = mask_visib.height;
  const RayDepth ray = ray_depth(model, R, t, K, width, height, 1);
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::Vector3d& v : model.pts) p.push_back(R * v + t);
  std::vector<double> surface, depth_vs_ray;
  std::size_t visib_and = 0, visib_or = 0, mask_and = 0, mask_or = 0;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const double z = depth_mm[static_cast<std::size_t>(row) * width + col];
      const double zr = ray.at(row, col);
      const bool visib = mask_visib.at(row, col) == 255;
      // Visible by the reference: the model is hit and nothing is nearer (BOP's 15 mm delta).
      const bool ref_visib = zr > 0 && z > 0 && z >= zr - 15.0;
      visib_and += visib && ref_visib, visib_or += visib || ref_visib;
      const bool silhouette = mask.at(row, col) == 255;
      mask_and += silhouette && zr > 0, mask_or += silhouette || zr > 0;
      if (!visib || !(z > 0)) continue;
      ++g.visib_pixels;
      const Eigen::Vector3d q((col - K(0, 2)) * z / K(0, 0), (row - K(1, 2)) * z / K(1, 1), z);
      double best = std::numeric_limits<double>::infinity();
      for (const auto& f : model.faces)
        best = std::min(best, point_triangle_distance(q, p[f[0]], p[f[1]], p[f[2]]));
      surface.push_back(best);
      if (zr > 0) depth_vs_ray.push_back(std::abs(z - zr));
    }
  }
  g.median_surface_mm = quantile(surface, 0.5);
  g.p95_surface_mm = quantile(surface, 0.95);
  g.median_depth_vs_ray_mm = quantile(depth_vs_ray, 0.5);
  g.max_depth_vs_ray_mm =
      depth_vs_ray.empty() ? 0.0 : *std::max_element(depth_vs_ray.begin(), depth_vs_ray.end());
  g.mask_visib_iou = visib_or > 0 ? static_cast<double>(visib_and) / visib_or : 1.0;
  g.mask_iou = mask_or > 0 ? static_cast<double>(mask_and) / mask_or : 1.0;
  std::vector<std::pair<int, int>> xy;
  for (int row = -height; row < 2 * height; ++row)
    for (int col = -width; col < 2 * width; ++col)
      if (ray.at(row, col) > 0) xy.emplace_back(col, row);
  g.ray_canvas_pixels = xy.size();
  if (!xy.empty()) g.ray_bbox_obj = calc_2d_bbox(xy);
  return g;
}

}  // namespace vtr::bop_test
