// perception/adaptor_detector.h: on synthetic colour images of the adaptor face (ring, bore gap,
// poppet and three lugs, drawn by projecting frame A's geometry through K at a known pose onto a
// textured background) the detector finds the face circle within 0.5 px (issue 20 asks 1 px) and
// the lugs' phase within 1 deg, and its box is the flange outline's (the truth box's extent); it
// rejects a plain disc without bore (Hough finds it; the template test and the face-ellipse step
// reject it), a ring without lugs, and a blob image; its features give the PnP pose
// (perception/adaptor_pnp.h) within 3 mm and 0.5 deg face-on, and with ellipse_features within
// 3 deg of a 20 deg tilt that the fronto-parallel model loses; the oracle box is deterministic
// for a seed and has the requested spread.
#include "perception/adaptor_detector.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "interfaces/refuelling_adaptor.h"
#include "perception/adaptor_pnp.h"

namespace vtr {
namespace adaptor_detector_test {

namespace ra = refuelling_adaptor;

Eigen::Matrix3d test_K() {
  Eigen::Matrix3d K;
  K << 420.0, 0.0, 159.5, 0.0, 420.0, 119.5, 0.0, 0.0, 1.0;
  return K;
}

// What to draw of the adaptor.
struct Parts {
  bool bore = true;  // dark gap + poppet inside the ring (else a plain bright disc)
  bool lugs = true;
  Eigen::Matrix3d tilt = Eigen::Matrix3d::Identity();  // turns the face about its centre
};

constexpr int kShift = 4;  // sub-pixel drawing

cv::Point fixed_point(const Eigen::Matrix3d& K, const Eigen::Vector3d& p) {
  const double u = K(0, 0) * p.x() / p.z() + K(0, 2), v = K(1, 1) * p.y() / p.z() + K(1, 2);
  return {static_cast<int>(std::lround(u * (1 << kShift))),
          static_cast<int>(std::lround(v * (1 << kShift)))};
}

// The face centre at camera-frame position `c` (face plane z = c.z, fronto-parallel), lug 0 at
// image angle `lug0_psi` (radians, atan2(v, u)); a point (rho, psi, z_A) of frame A sits at
// c + (rho cos psi, rho sin psi, -z_A) in the camera frame.
Eigen::Vector3d at(const Eigen::Vector3d& c, double rho, double psi, double z_A,
                   const Eigen::Matrix3d& tilt = Eigen::Matrix3d::Identity()) {
  return c + tilt * Eigen::Vector3d(rho * std::cos(psi), rho * std::sin(psi), -z_A);
}

void fill_disc(cv::Mat& img, const Eigen::Matrix3d& K, const Eigen::Vector3d& c, double rho,
               double z_A, const cv::Scalar& colour,
               const Eigen::Matrix3d& tilt = Eigen::Matrix3d::Identity()) {
  std::vector<cv::Point> poly;
  for (int i = 0; i < 256; ++i)
    poly.push_back(fixed_point(K, at(c, rho, 2 * M_PI * i / 256, z_A, tilt)));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, colour, cv::LINE_AA, kShift);
}

cv::Mat textured_background(int seed) {
  cv::Mat img(240, 320, CV_8UC3);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(img, cv::RNG::UNIFORM, cv::Scalar(70, 80, 60), cv::Scalar(130, 140, 120));
  cv::GaussianBlur(img, img, cv::Size(0, 0), 2.0);
  for (int i = 0; i < 25; ++i) {  // panel seams, rivets, stains
    const cv::Point a(rng.uniform(0, 320), rng.uniform(0, 240));
    const cv::Scalar col(rng.uniform(40, 170), rng.uniform(40, 170), rng.uniform(40, 170));
    if (i % 2 == 0)
      cv::line(img, a, a + cv::Point(rng.uniform(-80, 80), rng.uniform(-80, 80)), col, 1,
               cv::LINE_AA);
    else
      cv::rectangle(img, a, a + cv::Point(rng.uniform(3, 25), rng.uniform(3, 25)), col, cv::FILLED);
  }
  return img;
}

// Supersampling factor of the drawings: OpenCV's polygon fill covers about 0.5 px (0.65 px
// anti-aliased) more radius than its polygon, so the shapes are drawn at kSuper x the
// resolution with K scaled to match and averaged down (cv::INTER_AREA): 0.06 px left.
constexpr int kSuper = 8;

// K of the kSuper x image (pixel centres at integers in both: u_hi = S (u + 0.5) - 0.5).
Eigen::Matrix3d super_K(const Eigen::Matrix3d& K) {
  Eigen::Matrix3d Kh = K;
  Kh(0, 0) *= kSuper, Kh(1, 1) *= kSuper;
  Kh(0, 2) = kSuper * (K(0, 2) + 0.5) - 0.5, Kh(1, 2) = kSuper * (K(1, 2) + 0.5) - 0.5;
  return Kh;
}

cv::Mat downsampled(const cv::Mat& hi) {
  cv::Mat lo;
  cv::resize(hi, lo, cv::Size(hi.cols / kSuper, hi.rows / kSuper), 0, 0, cv::INTER_AREA);
  return lo;
}

// RGB image of the adaptor with its face centre at camera-frame point c.
cv::Mat draw_adaptor(const Eigen::Matrix3d& K_lo, const Eigen::Vector3d& c, double lug0_psi,
                     const Parts& parts, int seed) {
  const Eigen::Matrix3d K = super_K(K_lo);
  cv::Mat img;
  cv::resize(textured_background(seed), img, cv::Size(), kSuper, kSuper, cv::INTER_NEAREST);
  fill_disc(img, K, c, ra::kFlangeRadius_m, ra::kFlangeTopZ_m, cv::Scalar(95, 100, 105),
            parts.tilt);
  if (parts.lugs)
    for (int k = 0; k < 3; ++k) {  // the lug's top face, z_A = -0.012
      std::vector<cv::Point> poly;
      const double mid = lug0_psi + k * 2 * M_PI / 3, half = 0.5 * ra::kLugWidth_rad;
      for (int i = 0; i <= 16; ++i)
        poly.push_back(fixed_point(K, at(c, ra::kLugOuterRadius_m, mid - half + 2 * half * i / 16,
                                         ra::kLugTopZ_m, parts.tilt)));
      for (int i = 16; i >= 0; --i)
        poly.push_back(fixed_point(K, at(c, ra::kLugInnerRadius_m, mid - half + 2 * half * i / 16,
                                         ra::kLugTopZ_m, parts.tilt)));
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(205, 205, 210),
                   cv::LINE_AA, kShift);
    }
  fill_disc(img, K, c, ra::kFaceOuterRadius_m, 0.0, cv::Scalar(225, 225, 230), parts.tilt);
  if (parts.bore) {
    fill_disc(img, K, c, ra::kBoreRadius_m, 0.0, cv::Scalar(25, 25, 30), parts.tilt);
    fill_disc(img, K, c, ra::kPoppetRadius_m, ra::kPoppetZ_m, cv::Scalar(90, 85, 95), parts.tilt);
  }
  return downsampled(img);
}

struct Truth {
  cv::Point2d centre;
  double radius;
};

// The face disc as drawn: centroid and area-equivalent radius of the same drawing on a black
// mask; within 0.1 px of the geometric projection (see kSuper).
Truth drawn_face(const Eigen::Matrix3d& K, const Eigen::Vector3d& c) {
  cv::Mat mask(240 * kSuper, 320 * kSuper, CV_8UC1, cv::Scalar(0));
  fill_disc(mask, super_K(K), c, ra::kFaceOuterRadius_m, 0.0, cv::Scalar(255));
  const cv::Moments m = cv::moments(downsampled(mask));
  const Truth t{{m.m10 / m.m00, m.m01 / m.m00}, std::sqrt(m.m00 / 255.0 / M_PI)};
  const double geometric_r = K(0, 0) * ra::kFaceOuterRadius_m / c.z();
  EXPECT_NEAR(t.radius, geometric_r, 0.1);
  EXPECT_NEAR(t.centre.x, K(0, 0) * c.x() / c.z() + K(0, 2), 0.1);
  EXPECT_NEAR(t.centre.y, K(1, 1) * c.y() / c.z() + K(1, 2), 0.1);
  return t;
}

double angle_diff(double a, double b) {
  const double period = 2 * M_PI / 3;
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

AdaptorDetectorParams params() {
  AdaptorDetectorParams p;
  p.min_distance_m = 0.4;
  p.max_distance_m = 2.0;
  return p;
}

TEST(AdaptorDetector, FindsTheFaceCircleWithin1PxAndTheLugPhase) {
  const Eigen::Matrix3d K = test_K();
  struct Case {
    Eigen::Vector3d c;
    double psi;
  };
  const std::vector<Case> cases = {{{0.0, 0.0, 0.6}, 0.3},
                                   {{0.05, -0.03, 0.8}, 1.4},
                                   {{-0.08, 0.04, 1.0}, 2.0},
                                   {{0.03, 0.05, 1.4}, 0.9}};
  int seed = 1;
  for (const Case& k : cases) {
    const cv::Mat img = draw_adaptor(K, k.c, k.psi, Parts{}, seed++);
    const Truth t = drawn_face(K, k.c);
    const std::optional<AdaptorDetection> d = detect_adaptor(img, K, params());
    ASSERT_TRUE(d) << "range " << k.c.z();
    std::printf(
        "range %.1f m r %.1f px: centre error %.3f px radius error %.3f px, lug phase "
        "error %.3f deg, template %.3f lugs %.3f\n",
        k.c.z(), t.radius, cv::norm(d->centre_px - t.centre), d->radius_px - t.radius,
        angle_diff(d->lug_angles_rad[0], k.psi) * 180 / M_PI, d->template_score, d->lug_score);
    // Issue 20 asks for 1 px; measured below 0.1 px (centre) and 0.06 px (radius).
    EXPECT_LT(cv::norm(d->centre_px - t.centre), 0.5) << "range " << k.c.z();
    EXPECT_NEAR(d->radius_px, t.radius, 0.5) << "range " << k.c.z();
    EXPECT_LT(angle_diff(d->lug_angles_rad[0], k.psi), 1.0 * M_PI / 180) << "range " << k.c.z();
    EXPECT_GE(d->lug_angles_rad[0], 0.0);
    EXPECT_LT(d->lug_angles_rad[0], 2 * M_PI / 3);
    // The reported lug centre is the projection of lug k's centre (within the phase error).
    for (int j = 0; j < 3; ++j) {
      const double psi = d->lug_angles_rad[j];
      const Eigen::Vector3d lug = at(k.c, ra::kLugCentreRadius_m, psi, ra::kLugCentreZ_m);
      const cv::Point2d expect(K(0, 0) * lug.x() / lug.z() + K(0, 2),
                               K(1, 1) * lug.y() / lug.z() + K(1, 2));
      EXPECT_LT(cv::norm(d->lug_centres_px[j] - expect), 1.0);
    }
    // The box spans the whole outline: the flange rim (0.075 m at 0.063 m behind the face, the
    // middle of its edge), centred where the rim's centre projects, (fx x / (z + 0.063) + cx,
    // fy y / (z + 0.063) + cy), and with diameter 2 fx 0.075 / (z + 0.063) (the drawn flange
    // disc's top face at 0.060 m: within 1 px).
    const double z_rim = k.c.z() + 0.063;
    EXPECT_NEAR(d->box_px.x + 0.5 * d->box_px.width, K(0, 0) * k.c.x() / z_rim + K(0, 2), 0.3);
    EXPECT_NEAR(d->box_px.y + 0.5 * d->box_px.height, K(1, 1) * k.c.y() / z_rim + K(1, 2), 0.3);
    const double flange_diameter = 2 * K(0, 0) * ra::kFlangeRadius_m / (k.c.z() + 0.063);
    EXPECT_NEAR(d->box_px.width, flange_diameter, 1.0) << "range " << k.c.z();
    EXPECT_NEAR(d->box_px.height, flange_diameter, 1.0) << "range " << k.c.z();
  }
}

TEST(AdaptorDetector, DetectionFeedsThePnpPose) {
  // Fronto-parallel truth with lug 0 at image angle psi: x_A = (cos psi, sin psi, 0),
  // y_A = z_A x x_A = (sin psi, -cos psi, 0), z_A = (0, 0, -1) in the camera frame.
  const Eigen::Matrix3d K = test_K();
  const double psi = 1.1;
  const Eigen::Vector3d c(0.04, -0.02, 0.8);
  Eigen::Matrix3d R;
  R.col(0) << std::cos(psi), std::sin(psi), 0.0;
  R.col(1) << std::sin(psi), -std::cos(psi), 0.0;
  R.col(2) << 0.0, 0.0, -1.0;
  const std::optional<AdaptorDetection> d =
      detect_adaptor(draw_adaptor(K, c, psi, Parts{}, 21), K, params());
  ASSERT_TRUE(d);
  // Rolled 120 deg: the prior picks the assignment whose pose is nearest it.
  const Eigen::Matrix3d prior =
      R * Eigen::AngleAxisd(2 * M_PI / 3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (const bool with_prior : {false, true}) {
    const std::optional<AdaptorPose> pose =
        with_prior ? adaptor_pose_from_detection(*d, K, prior) : adaptor_pose_from_detection(*d, K);
    ASSERT_TRUE(pose);
    const Eigen::Matrix3d expected = with_prior ? prior : R;
    const double rot_err = rotation_angle_between_rad(pose->R_CA, expected);
    std::printf(
        "pose from the detection (prior %d): position error %.2f mm, rotation error %.3f "
        "deg, RMS reprojection %.3f px\n",
        with_prior, 1e3 * (pose->p_CA_m - c).norm(), rot_err * 180 / M_PI,
        pose->rms_reprojection_px);
    // Measured 2.2 mm and 0.03 deg (the fitted radius, 0.02-0.05 px short of the drawn face on a
    // 23 px radius, is 1-2 mm of range at 0.8 m).
    EXPECT_LT((pose->p_CA_m - c).norm(), 0.003);
    EXPECT_LT(rot_err, 0.5 * M_PI / 180);
  }
}

// Smallest geodesic angle between R_a and R_b Rz(k 120 deg), k = 0..2 (the lug symmetry), rad.
double symmetric_angle(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  double best = M_PI;
  for (int k = 0; k < 3; ++k)
    best =
        std::min(best, rotation_angle_between_rad(
                           R_a, R_b * Eigen::AngleAxisd(k * 2 * M_PI / 3, Eigen::Vector3d::UnitZ())
                                          .toRotationMatrix()));
  return best;
}

TEST(AdaptorDetector, EllipseFeaturesLetPnpSeeTheTiltThatTheFrontoParallelModelMisses) {
  // A face tilted by 20 deg about an axis in the image plane, drawn through the true projection
  // of the face, lug and flange geometry (dense polygons through K): the truth rotation is
  // tilt x the fronto-parallel R (lug 0 at image angle psi before the tilt).
  const Eigen::Matrix3d K = test_K();
  const double psi = 0.7, tilt_deg = 20.0;
  const Eigen::Vector3d c(0.02, -0.01, 0.8);
  Parts tilted;
  tilted.tilt = Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized())
                    .toRotationMatrix();
  Eigen::Matrix3d R_fp;
  R_fp.col(0) << std::cos(psi), std::sin(psi), 0.0;
  R_fp.col(1) << std::sin(psi), -std::cos(psi), 0.0;
  R_fp.col(2) << 0.0, 0.0, -1.0;
  const Eigen::Matrix3d R_true = tilted.tilt * R_fp;
  const cv::Mat img = draw_adaptor(K, c, psi, tilted, 41);
  double err_deg[2] = {0, 0}, pos_mm[2] = {0, 0};
  for (const bool ellipse : {false, true}) {
    AdaptorDetectorParams p = params();
    p.ellipse_features = ellipse;
    const std::optional<AdaptorDetection> d = detect_adaptor(img, K, p);
    ASSERT_TRUE(d) << "ellipse features " << ellipse;
    const std::optional<AdaptorPose> pose = adaptor_pose_from_detection(*d, K, R_true);
    ASSERT_TRUE(pose) << "ellipse features " << ellipse;
    err_deg[ellipse] = symmetric_angle(pose->R_CA, R_true) * 180 / M_PI;
    pos_mm[ellipse] = 1e3 * (pose->p_CA_m - c).norm();
    std::printf("tilt %.0f deg, %s features: rotation error %.2f deg, position error %.2f mm\n",
                tilt_deg, ellipse ? "ellipse" : "fronto-parallel", err_deg[ellipse],
                pos_mm[ellipse]);
  }
  // The fronto-parallel model sees the face nearly face-on: most of the tilt is lost.
  EXPECT_GT(err_deg[0], 0.5 * tilt_deg);
  // The ellipse features recover it (measured values printed above).
  EXPECT_LT(err_deg[1], 3.0);
  EXPECT_LT(pos_mm[1], 10.0);
}

TEST(AdaptorDetector, ObliqueFacesUpTo20DegreesAreFoundWithTheirEllipse) {
  // Faces tilted up to 20 deg (ellipses with axis ratio cos tilt) are found, the ellipse centre
  // near the projected face centre and its axis ratio near cos tilt (measured within 0.001). The
  // header states the limits measured on the rendered scene.
  const Eigen::Matrix3d K = test_K();
  const Eigen::Vector3d c(0.03, 0.02, 0.8);
  const cv::Point2d centre(K(0, 0) * c.x() / c.z() + K(0, 2), K(1, 1) * c.y() / c.z() + K(1, 2));
  for (const double tilt_deg : {10.0, 20.0}) {
    Parts tilted;
    tilted.tilt = Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized())
                      .toRotationMatrix();
    const std::optional<AdaptorDetection> d =
        detect_adaptor(draw_adaptor(K, c, 0.7, tilted, 31), K, params());
    ASSERT_TRUE(d) << "tilt " << tilt_deg;
    const double ratio = std::min(d->ellipse_px.size.width, d->ellipse_px.size.height) /
                         std::max(d->ellipse_px.size.width, d->ellipse_px.size.height);
    std::printf("tilt %.0f deg: centre error %.3f px, ellipse axis ratio %.4f (cos tilt %.4f)\n",
                tilt_deg, cv::norm(d->centre_px - centre), ratio, std::cos(tilt_deg * M_PI / 180));
    EXPECT_LT(cv::norm(d->centre_px - centre), 1.0) << "tilt " << tilt_deg;
    EXPECT_NEAR(ratio, std::cos(tilt_deg * M_PI / 180), 0.01) << "tilt " << tilt_deg;
  }
}

TEST(AdaptorDetector, PlainDiscIsFoundByHoughAndRejectedByTheTemplateAndTheEllipseStep) {
  const Eigen::Matrix3d K = test_K();
  const Eigen::Vector3d c(0.02, 0.01, 0.8);
  Parts plain;
  plain.bore = false;  // lugs kept: the lug test alone would accept it
  const cv::Mat img = draw_adaptor(K, c, 0.5, plain, 7);
  const Truth t = drawn_face(K, c);
  const std::vector<AdaptorCircleCandidate> hough = adaptor_hough_candidates(img, K, params());
  bool found = false;
  for (const AdaptorCircleCandidate& h : hough)
    found =
        found || (cv::norm(h.centre_px - t.centre) < 2.0 && std::abs(h.radius_px - t.radius) < 2.0);
  EXPECT_TRUE(found) << "Hough alone accepts the plain disc";
  const cv::Mat grey = adaptor_grey_image(img);
  const double plain_score = adaptor_template_score(grey, t.centre, t.radius, 0.35);
  EXPECT_LT(plain_score, params().min_template_score);
  // Without the template test the disc is still refused: the face-ellipse step (5) needs the
  // dark inner disc's edge, which a plain disc lacks.
  AdaptorDetectorParams no_template = params();
  no_template.min_template_score = -1.0;
  EXPECT_FALSE(detect_adaptor(img, K, no_template));
  EXPECT_FALSE(detect_adaptor(img, K, params()));
  // The full face at the same place scores high.
  const cv::Mat full = draw_adaptor(K, c, 0.5, Parts{}, 7);
  EXPECT_GT(adaptor_template_score(adaptor_grey_image(full), t.centre, t.radius, 0.35), 0.8);
  std::printf("template score: plain disc %.3f, full face %.3f\n", plain_score,
              adaptor_template_score(adaptor_grey_image(full), t.centre, t.radius, 0.35));
}

TEST(AdaptorDetector, RingWithoutLugsIsRejectedByTheLugTest) {
  const Eigen::Matrix3d K = test_K();
  Parts no_lugs;
  no_lugs.lugs = false;
  const cv::Mat img = draw_adaptor(K, Eigen::Vector3d(0.0, 0.02, 0.7), 0.0, no_lugs, 11);
  EXPECT_FALSE(detect_adaptor(img, K, params()));
  AdaptorDetectorParams no_lug_test = params();
  no_lug_test.min_lug_score = -1.0;
  EXPECT_TRUE(detect_adaptor(img, K, no_lug_test));
}

TEST(AdaptorDetector, BlobImageGivesNoDetection) {
  const Eigen::Matrix3d K = test_K();
  cv::Mat img = textured_background(3);
  cv::RNG rng(99);
  for (int i = 0; i < 30; ++i)
    cv::circle(img, cv::Point(rng.uniform(0, 320), rng.uniform(0, 240)), rng.uniform(5, 40),
               cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)),
               cv::FILLED, cv::LINE_AA);
  EXPECT_FALSE(detect_adaptor(img, K, params()));
  EXPECT_FALSE(detect_adaptor(textured_background(4), K, params()));
}

TEST(AdaptorDetector, BadInputThrows) {
  const Eigen::Matrix3d K = test_K();
  EXPECT_THROW(detect_adaptor(cv::Mat(), K), std::invalid_argument);
  EXPECT_THROW(detect_adaptor(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), K), std::invalid_argument);
  AdaptorDetectorParams p;
  p.max_distance_m = p.min_distance_m;
  EXPECT_THROW(detect_adaptor(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), K, p),
               std::invalid_argument);
  Eigen::Matrix3d bad = K;
  bad(0, 0) = 0.0;
  EXPECT_THROW(detect_adaptor(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), bad), std::invalid_argument);
}

TEST(AdaptorDetector, OracleBoxIsDeterministicForASeedWithTheRequestedSpread) {
  const cv::Rect2d truth(100.0, 50.0, 40.0, 30.0);
  std::mt19937_64 a(5), b(5);
  const OracleBoxNoise noise{2.0};
  const cv::Rect2d first = oracle_adaptor_box(truth, noise, a);
  const cv::Rect2d again = oracle_adaptor_box(truth, noise, b);
  EXPECT_EQ(first, again);
  EXPECT_NE(first, truth);
  // Sigma 0: the truth, and still 4 draws of the engine.
  std::mt19937_64 c(5), d(5);
  EXPECT_EQ(oracle_adaptor_box(truth, OracleBoxNoise{0.0}, c), truth);
  d.discard(4);
  EXPECT_EQ(c(), d());
  // Spread of each edge over many draws: the sample sigma within 3 % of 2 px, mean within 0.05.
  std::mt19937_64 gen(42);
  const int n = 20000;
  double sum = 0, sum2 = 0, sum_right = 0;
  for (int i = 0; i < n; ++i) {
    const cv::Rect2d box = oracle_adaptor_box(truth, noise, gen);
    const double e = box.x - truth.x;
    sum += e, sum2 += e * e;
    sum_right += box.x + box.width - (truth.x + truth.width);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n), 2.0, 0.06);
  EXPECT_NEAR(sum_right / n, 0.0, 0.05);
  EXPECT_THROW(oracle_adaptor_box(truth, OracleBoxNoise{-1.0}, gen), std::invalid_argument);
  EXPECT_THROW(oracle_adaptor_box(cv::Rect2d(0, 0, -1, 1), noise, gen), std::invalid_argument);
}

}  // namespace adaptor_detector_test
}  // namespace vtr
