// The SGPR bound, its gradient and the predictions against the oracle cases of
// tests/data/sgpr (an independent implementation of GPflow's conventions), to 1e-6 relative,
// and the gradient against finite differences.
#include "sgp/sgpr.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace gpmppi::sgp {
namespace {

const std::string kGolden = GPMPPI_TEST_DATA_DIR "/sgpr/";

struct Case {
  Eigen::MatrixXd X, Z, Xtest;
  Eigen::VectorXd y, pred_mean, pred_var;
  Hyper hyper;
  nlohmann::json json;
};

Eigen::MatrixXd matrix(const nlohmann::json& j) {
  Eigen::MatrixXd m(j.size(), j[0].size());
  for (std::size_t r = 0; r < j.size(); ++r) {
    for (std::size_t c = 0; c < j[r].size(); ++c) m(r, c) = j[r][c].get<double>();
  }
  return m;
}
Eigen::VectorXd vector(const nlohmann::json& j) {
  Eigen::VectorXd v(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) v[i] = j[i].get<double>();
  return v;
}

std::optional<Case> load(const std::string& name) {
  std::ifstream in(kGolden + name);
  if (!in) return std::nullopt;
  Case c;
  in >> c.json;
  c.X = matrix(c.json["X"]);
  c.Z = matrix(c.json["Z"]);
  c.Xtest = matrix(c.json["Xtest"]);
  c.y = vector(c.json["y"]);
  c.pred_mean = vector(c.json["pred_mean"]);
  c.pred_var = vector(c.json["pred_var"]);
  const auto& h = c.json["hyper"];
  c.hyper.var = h["var"];
  c.hyper.lengthscales = {h["lengthscales"][0].get<double>(), h["lengthscales"][1].get<double>()};
  c.hyper.alpha = h["alpha"];
  c.hyper.likelihood_variance = h["likelihood_variance"];
  c.hyper.white = h["white"];
  c.hyper.mean = h["mean"];
  c.hyper.jitter = h["jitter"];
  return c;
}

::testing::AssertionResult relative(double got, double want, double tol = 1e-6) {
  const double err = std::abs(got - want) / std::max(1.0, std::abs(want));
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << got << " vs " << want << " (relative " << err << ")";
}

class Golden : public ::testing::TestWithParam<const char*> {};

TEST_P(Golden, BoundGradientAndPredictionMatchTheOracle) {
  const auto c = load(GetParam());
  ASSERT_TRUE(c) << kGolden << GetParam() << " is missing";
  Sgpr model(0.0, Sgpr::Precision::kDouble);  // every entry of Kuf, as GPflow
  ASSERT_TRUE(model.fit(c->X, c->y, c->Z, c->hyper));
  EXPECT_TRUE(relative(model.elbo(), c->json["elbo"].get<double>()));
  const Gradient g = model.gradient();
  const auto& want = c->json["grad"];
  EXPECT_TRUE(relative(g.var, want["var"]));
  EXPECT_TRUE(relative(g.lengthscales[0], want["lengthscales"][0]));
  EXPECT_TRUE(relative(g.lengthscales[1], want["lengthscales"][1]));
  EXPECT_TRUE(relative(g.alpha, want["alpha"]));
  EXPECT_TRUE(relative(g.likelihood_variance, want["likelihood_variance"]));
  EXPECT_TRUE(relative(g.white, want["white"]));
  EXPECT_TRUE(relative(g.mean, want["mean"]));
  const Eigen::MatrixXd gz = matrix(want["Z"]);
  for (Eigen::Index i = 0; i < gz.rows(); ++i) {
    for (Eigen::Index d = 0; d < 2; ++d)
      EXPECT_TRUE(relative(g.Z(i, d), gz(i, d))) << i << " " << d;
  }
  Eigen::VectorXd mean, var;
  model.predict(c->Xtest, mean, var);
  for (Eigen::Index i = 0; i < mean.size(); ++i) {
    ASSERT_TRUE(relative(mean[i], c->pred_mean[i])) << i;
    ASSERT_TRUE(relative(var[i], c->pred_var[i])) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Sgpr, Golden,
                         ::testing::Values("sgpr_n300_m30_seed2.json", "sgpr_n600_m60_seed1.json"));

// A small problem of our own, beside the oracle cases.
struct Small {
  Eigen::MatrixXd X{40, 2}, Z{8, 2};
  Eigen::VectorXd y{40};
  Hyper h;
  Small() {
    for (int i = 0; i < 40; ++i) {
      X(i, 0) = -1.5 + 3.0 * i / 39;
      X(i, 1) = 0.3 * std::sin(1.3 * i);
      y[i] = std::sin(2 * X(i, 0)) + 0.5 * X(i, 1) + 0.05 * std::cos(7.0 * i);
    }
    for (int i = 0; i < 8; ++i) {
      Z(i, 0) = -1.4 + 2.8 * i / 7;
      Z(i, 1) = 0.1 * std::cos(1.0 * i);
    }
    h.var = 0.9;
    h.lengthscales = {0.7, 0.5};
    h.alpha = 2.5;
    h.likelihood_variance = 0.04;
    h.white = 0.01;
    h.mean = 0.1;
  }
  double elbo(const Hyper& hh, const Eigen::MatrixXd& zz) const {
    Sgpr m(1e-6, Sgpr::Precision::kDouble);
    EXPECT_TRUE(m.fit(X, y, zz, hh));
    return m.elbo();
  }
};

TEST(Sgpr, GradientMatchesFiniteDifferences) {
  const Small s;
  Sgpr model(1e-6, Sgpr::Precision::kDouble);
  ASSERT_TRUE(model.fit(s.X, s.y, s.Z, s.h));
  const Gradient g = model.gradient();
  auto fd = [&](auto&& bump) {
    const double e = 1e-6;
    Hyper a = s.h, b = s.h;
    Eigen::MatrixXd za = s.Z, zb = s.Z;
    bump(a, za, e);
    bump(b, zb, -e);
    return (s.elbo(a, za) - s.elbo(b, zb)) / (2 * e);
  };
  EXPECT_NEAR(g.var, fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.var += e; }), 1e-4);
  EXPECT_NEAR(g.lengthscales[0],
              fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.lengthscales[0] += e; }), 1e-4);
  EXPECT_NEAR(g.lengthscales[1],
              fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.lengthscales[1] += e; }), 1e-4);
  EXPECT_NEAR(g.alpha, fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.alpha += e; }), 1e-4);
  EXPECT_NEAR(g.likelihood_variance,
              fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.likelihood_variance += e; }), 1e-3);
  EXPECT_NEAR(g.white, fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.white += e; }), 1e-3);
  EXPECT_NEAR(g.mean, fd([](Hyper& h, Eigen::MatrixXd&, double e) { h.mean += e; }), 1e-4);
  for (int i = 0; i < 8; ++i) {
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(g.Z(i, d), fd([&](Hyper&, Eigen::MatrixXd& z, double e) { z(i, d) += e; }), 1e-4)
          << i << " " << d;
    }
  }
}

TEST(Sgpr, InducingPointsAtTheDataGiveTheExactLogMarginalLikelihood) {
  const Small s;
  // With Z = X and no white term, Qff = Kff: the bound is exact. (The white term sits in Kff and
  // Kuu but not in Kuf, as in GPflow, so it would leave a gap.)
  Hyper h = s.h;
  h.white = 0;
  h.jitter = 1e-12;
  Sgpr model(1e-6, Sgpr::Precision::kDouble);
  ASSERT_TRUE(model.fit(s.X, s.y, s.X, h));
  // Exact GP: log N(y | mean, K + white I + s I).
  Eigen::MatrixXd K = rq_kernel(s.X, s.X, h);
  K.diagonal().array() += h.likelihood_variance;
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  const Eigen::VectorXd e = s.y.array() - h.mean;
  const double exact = -0.5 * e.dot(llt.solve(e)) - llt.matrixLLT().diagonal().array().log().sum() -
                       0.5 * s.X.rows() * std::log(2 * M_PI);
  EXPECT_NEAR(model.elbo(), exact, 1e-6 * std::abs(exact));
}

TEST(Sgpr, SingularKuuRaisesTheJitterAndRetries) {
  const Small s;
  Eigen::MatrixXd Z(6, 2);
  Z << 0, 0, 0, 0, 0.5, 0.1, 0.5, 0.1, 1, 0, 1, 0;  // every inducing input twice
  Hyper h = s.h;
  h.white = 0;
  h.jitter = 0;
  Sgpr model;
  ASSERT_TRUE(model.fit(s.X, s.y, Z, h));
  EXPECT_GT(model.jitter(), 0);
  EXPECT_LE(model.jitter(), 1e-6);
  EXPECT_TRUE(std::isfinite(model.elbo()));
}

TEST(Sgpr, NonFiniteInputFailsAfterBoundedRetries) {
  Small s;
  s.X(3, 0) = NAN;
  Sgpr model;
  EXPECT_FALSE(model.fit(s.X, s.y, s.Z, s.h));
}

// A scan-like problem: the whole circle of azimuth over many lengthscales, so the bands of Kuf hold
// a fraction of it. Banded and dense must agree to well under a millimetre; the gradient in alpha
// feels the dropped tails most (1e-4 relative here), which an optimiser does not notice.
struct Wide {
  Eigen::MatrixXd X{3000, 2}, Z{200, 2}, Xs{127 * 11, 2};
  Eigen::VectorXd y{3000};
  Hyper h;
  Wide() {
    for (int i = 0; i < 3000; ++i) {
      X(i, 0) = -M_PI + 2 * M_PI * ((i * 7919) % 3000) / 3000.0;  // not in azimuth order
      X(i, 1) = -0.26 + 0.52 * (i % 16) / 15.0;
      y[i] = 1.5 + std::sin(3 * X(i, 0)) * std::cos(4 * X(i, 1)) + 0.3 * std::sin(17 * X(i, 0));
    }
    for (int i = 0; i < 200; ++i) Z.row(i) = X.row(i * 15);
    for (int a = 0; a < 127; ++a) {
      for (int e = 0; e < 11; ++e)
        Xs.row(a * 11 + e) << -M_PI + 2 * M_PI * a / 126, -0.26 + 0.052 * e;
    }
    h.lengthscales = {0.09, 0.11};
    h.likelihood_variance = 0.05;
  }
};

TEST(Sgpr, BandedKufAgreesWithTheDenseOne) {
  const Wide w;
  Sgpr banded(1e-6, Sgpr::Precision::kDouble), dense(0.0, Sgpr::Precision::kDouble);
  ASSERT_TRUE(banded.fit(w.X, w.y, w.Z, w.h));
  ASSERT_TRUE(dense.fit(w.X, w.y, w.Z, w.h));
  EXPECT_LT(banded.band_fraction(), 0.5);  // the bands are what the test is about
  EXPECT_EQ(dense.band_fraction(), 1.0);
  EXPECT_NEAR(banded.elbo(), dense.elbo(), 1e-6 * std::abs(dense.elbo()));
  const Gradient gb = banded.gradient(), gd = dense.gradient();
  EXPECT_NEAR(gb.var, gd.var, 1e-4 * std::max(1.0, std::abs(gd.var)));
  EXPECT_NEAR(gb.lengthscales[0], gd.lengthscales[0], 1e-4 * std::abs(gd.lengthscales[0]));
  EXPECT_NEAR(gb.lengthscales[1], gd.lengthscales[1], 1e-4 * std::abs(gd.lengthscales[1]));
  EXPECT_NEAR(gb.alpha, gd.alpha, 1e-3 * std::max(1.0, std::abs(gd.alpha)));
  EXPECT_LT((gb.Z - gd.Z).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, gd.Z.cwiseAbs().maxCoeff()));
  Eigen::VectorXd mb, vb, md, vd;
  banded.predict(w.Xs, mb, vb);
  dense.predict(w.Xs, md, vd);
  EXPECT_LT((mb - md).cwiseAbs().maxCoeff(), 1e-4);  // 0.1 mm
  EXPECT_LT((vb - vd).cwiseAbs().maxCoeff(), 1e-5);
  std::printf(
      "band fraction %.3f, ELBO %.9g vs %.9g, alpha gradient %.6g vs %.6g, mean %.2g, "
      "variance %.2g\n",
      banded.band_fraction(), banded.elbo(), dense.elbo(), gb.alpha, gd.alpha,
      (mb - md).cwiseAbs().maxCoeff(), (vb - vd).cwiseAbs().maxCoeff());
}

// The arithmetic `gpmppi bench sgp` sets beside the core's peak: with every entry of Kuf kept,
// the counts are the dense formulas.
TEST(Sgpr, WorkCountsTheDenseFormulasWithoutBands) {
  const Small s;
  Sgpr model(0.0, Sgpr::Precision::kFloat);
  ASSERT_TRUE(model.fit(s.X, s.y, s.Z, s.h));
  const double n = 40, m = 8;
  const Sgpr::Work w = model.work();
  EXPECT_DOUBLE_EQ(w.fit_double, n * m * m + 2 * n * m + 4 * m * m * m / 3);
  EXPECT_DOUBLE_EQ(w.fit_entries, n * m + m * m);
  EXPECT_DOUBLE_EQ(w.gradient_double, 2 * m * m * m / 3 + 2 * m * m * m);
  EXPECT_DOUBLE_EQ(w.gradient_float, 2 * n * m * m + 4 * n * m);
  Sgpr in_double(0.0, Sgpr::Precision::kDouble);
  ASSERT_TRUE(in_double.fit(s.X, s.y, s.Z, s.h));
  EXPECT_DOUBLE_EQ(in_double.work().gradient_float, 0);
  EXPECT_DOUBLE_EQ(in_double.work().gradient_double, w.gradient_double + w.gradient_float);
}

// What evaluating the bands in float changes, on the same scan-like problem: the bound by a
// millionth of itself, each gradient component by a few ten-thousandths of the largest, the
// predictions by micrometres.
TEST(Sgpr, FloatBandsStayCloseToDouble) {
  const Wide w;
  Sgpr in_float(1e-6, Sgpr::Precision::kFloat), in_double(1e-6, Sgpr::Precision::kDouble);
  ASSERT_TRUE(in_float.fit(w.X, w.y, w.Z, w.h));
  ASSERT_TRUE(in_double.fit(w.X, w.y, w.Z, w.h));
  const double de = std::abs(in_float.elbo() - in_double.elbo()) / std::abs(in_double.elbo());
  EXPECT_LT(de, 1e-6);
  const Gradient gf = in_float.gradient(), gd = in_double.gradient();
  auto rel = [](double f, double d) { return std::abs(f - d) / std::max(1.0, std::abs(d)); };
  const double dz = (gf.Z - gd.Z).cwiseAbs().maxCoeff() / std::max(1.0, gd.Z.cwiseAbs().maxCoeff());
  const double dh = std::max({rel(gf.var, gd.var), rel(gf.lengthscales[0], gd.lengthscales[0]),
                              rel(gf.lengthscales[1], gd.lengthscales[1]), rel(gf.alpha, gd.alpha),
                              rel(gf.likelihood_variance, gd.likelihood_variance),
                              rel(gf.white, gd.white), rel(gf.mean, gd.mean)});
  EXPECT_LT(dh, 1e-4);
  EXPECT_LT(dz, 1e-4);
  Eigen::VectorXd mf, vf, md, vd;
  in_float.predict(w.Xs, mf, vf);
  in_double.predict(w.Xs, md, vd);
  const double dm = (mf - md).cwiseAbs().maxCoeff(), dv = (vf - vd).cwiseAbs().maxCoeff();
  EXPECT_LT(dm, 1e-4);  // 0.1 mm
  EXPECT_LT(dv, 1e-5);
  std::printf(
      "float vs double: ELBO %.2g relative, hyper gradient %.2g, Z gradient %.2g, mean %.2g, "
      "variance %.2g\n",
      de, dh, dz, dm, dv);
}

}  // namespace
}  // namespace gpmppi::sgp
