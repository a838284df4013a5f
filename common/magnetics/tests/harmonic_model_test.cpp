// The committed harmonic model: it is the one for this mover, it keeps the array's symmetries, and it can lift
// the mover (thesis §4.3) with the currents the amplifiers allow.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <Eigen/Dense>

#include "common/config/loader.hpp"
#include "common/geometry/euler.hpp"
#include "common/magnetics/from_config.hpp"
#include "common/magnetics/harmonic_model.hpp"
#include "common/magnetics/wrench_matrix.hpp"

namespace mf::magnetics {
namespace {

const std::string kRoot = MAGFLOOR_SOURCE_ROOT;

HarmonicModel committed() { return HarmonicModel::load(default_harmonic_model_path()); }

TEST(HarmonicModel, CommittedCoefficientsAreForTheConfiguredMover) {
  for (const char* name : {"prototype64-camera", "prototype64-laser", "magfloor-camera"}) {
    const auto inst = mf::config::load_installation_file(kRoot + "/deploy/config/" + name + ".textproto");
    EXPECT_EQ(committed().coefficients().fingerprint, magnetics_spec(inst).fingerprint()) << name;
  }
}

TEST(HarmonicModel, SavesAndLoadsTheSameText) {
  const HarmonicModel m = committed();
  const auto tmp = std::filesystem::temp_directory_path() / "mf_harmonic_roundtrip.json";
  m.save(tmp);
  EXPECT_EQ(HarmonicModel::load(tmp).to_json_text(), m.to_json_text());
  std::filesystem::remove(tmp);
}

TEST(HarmonicModel, BadFilesGetAClearError) {
  try {
    HarmonicModel::load("/nonexistent/model.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/model.json: harmonic model coefficients not found");
  }
  const auto tmp = std::filesystem::temp_directory_path() / "mf_harmonic_bad.json";
  std::ofstream(tmp) << "{\"fingerprint\": \"00\"}";
  try {
    HarmonicModel::load(tmp);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(tmp.string() + ": "), std::string::npos) << e.what();
  }
  std::filesystem::remove(tmp);
}

TEST(HarmonicModel, KeepsTheMirrorSymmetriesOfTheArray) {
  const HarmonicModel m = committed();
  // x -> -x: Fx, Ty, Tz even; Fy, Fz, Tx odd. y -> -y: Fy, Tx, Tz even; Fx, Fz, Ty odd.
  const double even_x[6] = {1, -1, -1, -1, 1, 1}, even_y[6] = {-1, 1, -1, 1, -1, 1};
  for (const auto& [x, y] : {std::pair{0.03, 0.05}, {0.15, 0.02}, {0.2, 0.17}, {0.05, 0.13}}) {
    const Wrench w = m.wrench(x, y, -0.006, 0.0), wx = m.wrench(-x, y, -0.006, 0.0), wy = m.wrench(x, -y, -0.006, 0.0);
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(wx[k], even_x[k] * w[k], 1e-12) << k;
      EXPECT_NEAR(wy[k], even_y[k] * w[k], 1e-12) << k;
    }
  }
}

// Turned, the array's mirrors turn the coil the other way: W(-x, y, psi) = M_x W(x, y, -psi) and the same in y; and the
// square coil repeats every quarter turn. Every yaw term must keep both, on the centre, edges and corners.
TEST(HarmonicModel, RelativeYawKeepsTheArraysMirrorsAndTheCoilsQuarterTurn) {
  const HarmonicModel m = committed();
  const double even_x[6] = {1, -1, -1, -1, 1, 1}, even_y[6] = {-1, 1, -1, 1, -1, 1};
  for (const auto& [x, y] : {std::pair{0.03, 0.05}, {0.15, 0.02}, {0.2, 0.17}, {0.05, 0.13}, {0.117, 0.03}})
    for (const double yaw : {0.1, 0.3, 0.6, -0.45}) {
      const Wrench w = m.wrench(x, y, -0.006, yaw), wx = m.wrench(-x, y, -0.006, -yaw), wy = m.wrench(x, -y, -0.006, -yaw);
      const Wrench quarter = m.wrench(x, y, -0.006, yaw + M_PI / 2);
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(wx[k], even_x[k] * w[k], 1e-9) << x << "," << y << " yaw " << yaw << " component " << k;
        EXPECT_NEAR(wy[k], even_y[k] * w[k], 1e-9) << x << "," << y << " yaw " << yaw << " component " << k;
        EXPECT_NEAR(quarter[k], w[k], 1e-9) << x << "," << y << " yaw " << yaw << " component " << k;
      }
    }
}

// Aligned, the yaw terms vanish: the model is §2.4's, with the same coefficients.
TEST(HarmonicModel, AlignedItIsTheThesisModel) {
  const HarmonicModel m = committed();
  const HarmonicModel aligned(m.coefficients().aligned());
  for (const auto& [x, y] : {std::pair{0.03, 0.05}, {0.15, 0.02}, {0.2, 0.17}, {0.117, 0.119}}) {
    EXPECT_EQ(m.wrench(x, y, -0.006, 0.0), aligned.wrench(x, y, -0.006, 0.0)) << x << "," << y;
    EXPECT_GT((m.wrench(x, y, -0.006, 0.5) - aligned.wrench(x, y, -0.006, 0.5)).norm(), 1e-3) << x << "," << y;
  }
}

// A coil on the boundary between the centre and an edge region (the prototype's sit there whenever the mover is
// at a position symmetric to the grid): the model must not jump as it crosses by a micrometre.
TEST(HarmonicModel, IsContinuousAcrossRegionBoundaries) {
  const auto m = committed();
  const double u0 = m.coefficients().center_half_width_m;
  for (const double cz : {-0.003, -0.0045, -0.006}) {
    for (const double other : {0.0, 0.0381, u0, 0.19}) {
      for (const double boundary : {u0, u0 + 0.006}) {
        const Wrench a = m.wrench(boundary - 1e-7, other, cz, 0.3), b = m.wrench(boundary + 1e-7, other, cz, 0.3);
        const Wrench c = m.wrench(other, boundary - 1e-7, cz, 0.3), d = m.wrench(other, boundary + 1e-7, cz, 0.3);
        EXPECT_LT((a - b).norm(), 1e-4 * (1 + a.norm())) << "x across " << boundary << " at y " << other << " cz " << cz;
        EXPECT_LT((c - d).norm(), 1e-4 * (1 + c.norm())) << "y across " << boundary << " at x " << other << " cz " << cz;
      }
    }
  }
}

TEST(HarmonicModel, CentreFollowsEquation28) {
  const HarmonicModel m = committed();
  const auto& c = m.coefficients();
  const double cz = -0.006, tau = c.pole_pitch_m;
  const double kz = c.kz_sign * std::exp(c.kz(cz));
  const Wrench w = m.wrench(0.01, 0.03, cz, 0.0);
  // To the single-precision trigonometry the model uses (1e-7, far below its fit error).
  EXPECT_NEAR(w[2], kz * std::sin(M_PI * 0.01 / tau) * std::sin(M_PI * 0.03 / tau), 1e-6 * std::abs(kz));
  // Deeper coils feel less: exponential decay.
  EXPECT_LT(std::abs(m.wrench(0.0254, 0.0254, -0.008, 0.0)[2]), std::abs(m.wrench(0.0254, 0.0254, -0.004, 0.0)[2]));
}

// The prototype's 8 x 8 coils at 76.2 mm (§3.1), the ones inside the 16 in. activation square (§4.3).
CoilSet active_prototype_coils(const MoverPoseInGlobal& pose) {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose.alpha_rad, pose.beta_rad, pose.gamma_rad);
  CoilSet set;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const Eigen::Vector3d c((i - 3.5) * 0.0762, (j - 3.5) * 0.0762, 0);
      const Eigen::Vector3d cm = mf::geometry::global_to_mover(r, pose.position_m, c);
      if (std::abs(cm.x()) <= 0.2032 && std::abs(cm.y()) <= 0.2032 && set.count < kMaxActiveCoils)
        set.position_in_global.col(set.count++) = c;
    }
  return set;
}

// eq. 4.6: the least-norm currents for a wrench in mover coordinates.
Eigen::VectorXd pinv_currents(const WrenchMatrix& gamma, int n, const Wrench& w) {
  const Eigen::MatrixXd g = gamma.leftCols(n);
  return g.transpose() * (g * g.transpose()).ldlt().solve(w);
}

TEST(Feasibility, LiftsTheMoverWithAtMost9AAtA6mmGap) {
  const HarmonicModel m = committed();
  struct Case {
    double x, y, yaw_deg;
  };
  // Centred over the prototype; and centred between two coils, where §6.4 turns the mover through 360 degrees.
  for (const Case c : {Case{0, 0, 0}, Case{0, -0.0381, 0}, Case{0, -0.0381, 30}, Case{0, -0.0381, 45}}) {
    MoverPoseInGlobal pose;
    pose.position_m = {c.x, c.y, 0.006};
    pose.gamma_rad = c.yaw_deg * M_PI / 180;
    const CoilSet coils = active_prototype_coils(pose);
    ASSERT_GE(coils.count, 16) << c.yaw_deg;
    WrenchMatrix gamma;
    harmonic_wrench_matrix(m, pose, coils, gamma);
    Wrench lift;
    lift << 0, 0, 65, 0, 0, 0;
    const Eigen::VectorXd i = pinv_currents(gamma, coils.count, lift);
    const Wrench achieved = gamma.leftCols(coils.count) * i;
    EXPECT_GE(achieved[2], 65.0 - 1e-9) << c.x << "," << c.y << " yaw " << c.yaw_deg;
    EXPECT_LE(i.cwiseAbs().maxCoeff(), 9.0) << c.x << "," << c.y << " yaw " << c.yaw_deg << ": " << i.transpose();
  }
}

TEST(WrenchMatrix, ColumnsAreTheModelInMoverCoordinates) {
  const HarmonicModel m = committed();
  MoverPoseInGlobal pose;
  pose.position_m = {0.01, -0.02, 0.006};
  pose.gamma_rad = 0.3;
  pose.alpha_rad = 0.002;
  CoilSet coils;
  coils.count = 2;
  coils.position_in_global.col(0) = Eigen::Vector3d(0.0381, 0.0381, 0);
  coils.position_in_global.col(1) = Eigen::Vector3d(-0.1143, 0.0381, 0.001);
  WrenchMatrix gamma;
  harmonic_wrench_matrix(m, pose, coils, gamma);
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose.alpha_rad, 0, pose.gamma_rad);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d c = r.transpose() * (coils.position_in_global.col(i) - pose.position_m);
    EXPECT_TRUE(gamma.col(i).isApprox(m.wrench(c.x(), c.y(), c.z(), -pose.gamma_rad)));
  }
  EXPECT_TRUE(gamma.rightCols(kMaxActiveCoils - 2).isZero());
}

}  // namespace
}  // namespace mf::magnetics
