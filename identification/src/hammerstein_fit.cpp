#include "pneuma/ident/hammerstein_fit.hpp"

#include <chrono>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "pneuma/model/hammerstein.hpp"
#include "solve.hpp"

namespace pneuma::ident {

namespace {

const char* kNames[7] = {"alpha4", "alpha3", "alpha2", "alpha1", "M", "C", "K"};

/// One shooting segment: residuals y_sim − y over its samples, then (if it has a
/// successor) the weighted continuity residuals to the next segment's initial state.
class Segment final : public ceres::CostFunction {
 public:
  Segment(const double* u, const double* y, int n, double dt, bool has_next, double w, const double* sa,
          const double* sl, const double* sz)
      : u_(u), y_(y), n_(n), dt_(dt), next_(has_next), w_(w), sa_(sa), sl_(sl), sz_(sz) {
    set_num_residuals(n + (has_next ? 2 : 0));
    auto& b = *mutable_parameter_block_sizes();
    b = {4, 3, 2};
    if (has_next) b.push_back(2);
    sim_.resize(n);
    sens_.resize(static_cast<std::size_t>(n) * 9);
  }
  bool Evaluate(double const* const* p, double* res, double** jac) const override {
    double alpha[4], lin[3], z0[2];
    for (int i = 0; i < 4; ++i) alpha[i] = p[0][i] * sa_[i];
    for (int i = 0; i < 3; ++i) lin[i] = p[1][i] * sl_[i];
    for (int i = 0; i < 2; ++i) z0[i] = p[2][i] * sz_[i];
    if (!(lin[0] > 0.0) || !(lin[1] >= 0.0) || !(lin[2] >= 0.0)) return false;
    const bool want = jac != nullptr;
    // The model the controller steps (pneuma/model/hammerstein.hpp), with its sensitivities.
    const model::LinearElement element({.m = lin[0], .c = lin[1], .k = lin[2]}, dt_);
    model::ElementSensitivity ds;
    if (want) ds = element.sensitivity();
    double z_end[2], s_end[2 * model::kSensitivities];
    model::simulate(element, model::Vector4(alpha[0], alpha[1], alpha[2], alpha[3]), {u_, static_cast<std::size_t>(n_)},
                    Eigen::Vector2d(z0[0], z0[1]), sim_.data(), want ? &ds : nullptr, want ? sens_.data() : nullptr,
                    z_end, want ? s_end : nullptr);
    for (int k = 0; k < n_; ++k) res[k] = sim_[k] - y_[k];
    const double wr[2] = {w_ * 10.0 * dt_, w_};
    if (next_) {
      for (int i = 0; i < 2; ++i) res[n_ + i] = wr[i] * (z_end[i] - p[3][i] * sz_[i]);
    }
    if (!want) return true;
    const double* scales[3] = {sa_, sl_, sz_};
    const int offs[3] = {0, 4, 7}, sizes[3] = {4, 3, 2};
    for (int b = 0; b < 3; ++b) {
      if (!jac[b]) continue;
      for (int k = 0; k < n_; ++k)
        for (int j = 0; j < sizes[b]; ++j) jac[b][k * sizes[b] + j] = sens_[k * 9 + offs[b] + j] * scales[b][j];
      if (next_)
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < sizes[b]; ++j)
            jac[b][(n_ + i) * sizes[b] + j] = wr[i] * s_end[i * 9 + offs[b] + j] * scales[b][j];
    }
    if (next_ && jac[3]) {
      for (int k = 0; k < n_ * 2; ++k) jac[3][k] = 0.0;
      jac[3][n_ * 2 + 0] = -wr[0] * sz_[0];
      jac[3][n_ * 2 + 1] = 0.0;
      jac[3][n_ * 2 + 2] = 0.0;
      jac[3][n_ * 2 + 3] = -wr[1] * sz_[1];
    }
    return true;
  }

 private:
  const double *u_, *y_;
  int n_;
  double dt_;
  bool next_;
  double w_;
  const double *sa_, *sl_, *sz_;
  mutable std::vector<double> sim_, sens_;
};

struct Part {
  std::vector<double> u, y;  ///< y in the model's length unit
  std::size_t split = 0;
  double dt = 0.0;
  std::string file;
  std::vector<double> t;
};

/// Equation error: y(k+2) = a1 y(k+1) + a2 y(k) + b1·Ũ(k+1) + b2·Ũ(k), then the
/// continuous element from the poles and the gains under the chosen normalisation.
bool arx_guess(const std::vector<Part>& parts, Normalisation norm, model::HammersteinParams& h) {
  std::size_t rows = 0;
  for (const auto& p : parts) rows += p.split > 2 ? p.split - 2 : 0;
  if (rows < 20) return false;
  Eigen::MatrixXd a(rows, 10);
  Eigen::VectorXd b(rows);
  std::size_t r = 0;
  for (const auto& p : parts)
    for (std::size_t k = 0; k + 2 < p.split; ++k, ++r) {
      const double f1 = p.u[k + 1], f0 = p.u[k];
      a.row(r) << p.y[k + 1], p.y[k], model::regressor(f1).transpose(), model::regressor(f0).transpose();
      b[r] = p.y[k + 2];
    }
  Eigen::VectorXd col = a.colwise().norm().transpose();
  for (int i = 0; i < col.size(); ++i) col[i] = col[i] > 0 ? col[i] : 1.0;
  const Eigen::VectorXd th = (a * col.cwiseInverse().asDiagonal()).colPivHouseholderQr().solve(b).cwiseQuotient(col);
  const double a1 = th[0], a2 = th[1], dt = parts.front().dt;
  const std::complex<double> disc = std::sqrt(std::complex<double>(a1 * a1 + 4.0 * a2));
  const std::complex<double> z1 = 0.5 * (a1 + disc), z2 = 0.5 * (a1 - disc);
  if (std::abs(z1) >= 1.0 || std::abs(z2) >= 1.0 || std::abs(z1) == 0.0 || std::abs(z2) == 0.0) return false;
  const std::complex<double> s1 = std::log(z1) / dt, s2 = std::log(z2) / dt;
  const double c_m = -(s1 + s2).real(), k_m = (s1 * s2).real();
  double g[4];
  for (int j = 0; j < 4; ++j) g[j] = (th[2 + j] + th[6 + j]) / (1.0 - a1 - a2);  // α_j / K'
  if (!(c_m > 0.0) || !(k_m > 0.0) || !(g[2] > 0.0)) return false;
  model::ElementParams& e = h.element;
  if (norm == Normalisation::alpha2) {
    e.k = 1.0 / g[2];
    e.m = e.k / k_m;
  } else {
    e.m = 1.0;
    e.k = k_m;
  }
  e.c = c_m * e.m;
  for (int j = 0; j < 4; ++j) h.alpha[j] = g[j] * e.k;
  return std::isfinite(e.m) && std::isfinite(e.c) && std::isfinite(e.k);
}

}  // namespace

FitResult fit_hammerstein(const std::vector<Experiment>& data, const HammersteinOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (data.empty()) throw InputError("no experiments to fit");
  if (o.length_unit != "m" && o.length_unit != "mm")
    throw InputError("length unit must be m or mm (got '" + o.length_unit + "')");
  if (o.segment_samples < 20) throw InputError("segment length must be at least 20 samples");
  if (!(o.control.validation >= 0.0 && o.control.validation < 0.9))
    throw InputError("the validation fraction must be in [0, 0.9)");
  const double lscale = o.length_unit == "mm" ? 1e3 : 1.0;
  std::vector<Part> parts;
  double su[4] = {0, 0, 0, 0}, sy = 0.0, sdy = 0.0;
  std::size_t n_all = 0;
  for (const auto& e : data) {
    Part p;
    p.file = e.file;
    p.dt = e.dt;
    p.t = e.t;
    p.u = e.at("u");
    p.y = e.at("y");
    for (double& v : p.y) v *= lscale;
    p.split = static_cast<std::size_t>(std::floor((1.0 - o.control.validation) * static_cast<double>(p.u.size())));
    if (std::abs(e.dt - data.front().dt) > 1e-9 * e.dt)
      throw InputError(located(e.file, 0, 0, "sample period differs from the first experiment's (resample them)"));
    for (std::size_t k = 0; k < p.split; ++k) {
      const double f = p.u[k];
      su[0] += f * f * f * f * f * f;
      su[1] += f * f * f * f;
      su[2] += f * f;
      su[3] += 1.0;
      sy += p.y[k] * p.y[k];
      if (k > 0) sdy += (p.y[k] - p.y[k - 1]) * (p.y[k] - p.y[k - 1]) / (e.dt * e.dt);
    }
    n_all += p.split;
    parts.push_back(std::move(p));
  }
  const std::size_t need = 7 * 50;
  if (n_all < need)
    throw InputError("too little data to identify the Hammerstein model: " + std::to_string(n_all) +
                     " estimation samples, at least " + std::to_string(need) + " are needed (50 per parameter)");

  model::HammersteinParams h;
  const bool arx_ok = arx_guess(parts, o.normalisation, h);
  FitResult r;
  if (!arx_ok) {
    r.warnings.push_back("the equation-error initial guess failed (unstable or non-physical); started from "
                         "α = [0, 0, 1, 0], M' = C' = K' = 1 unless given");
    h = model::HammersteinParams{};
  }
  r.extra.emplace_back("arx_M", h.element.m);
  r.extra.emplace_back("arx_C", h.element.c);
  r.extra.emplace_back("arx_K", h.element.k);
  const double n_d = static_cast<double>(n_all);
  const double rms_f = std::sqrt(su[2] / n_d) + 1e-12;
  detail::Block alpha, lin;
  const std::string lu = o.length_unit;
  for (int j = 0; j < 4; ++j) {
    const double s = rms_f / (std::sqrt(su[j] / n_d) + 1e-12);
    alpha.add(kNames[j], h.alpha[j], s, j == 3 ? "N" : j == 2 ? "" : j == 1 ? "1/N" : "1/N^2");
  }
  lin.add("M", h.element.m, h.element.m, "N*s^2/" + lu);
  lin.add("C", h.element.c, h.element.c, "N*s/" + lu);
  lin.add("K", h.element.k, h.element.k, "N/" + lu);
  for (int i = 0; i < 3; ++i) lin.lower[i] = 1e-12 * lin.value[i];
  if (o.normalisation == Normalisation::alpha2) {
    alpha.value[2] = 1.0;
    alpha.fixed[2] = 1;
  } else {
    lin.value[0] = 1.0;
    lin.fixed[0] = 1;
  }
  auto set = [&](const std::map<std::string, double>& m, bool fix) {
    for (const auto& [name, v] : m) {
      detail::Block* b = nullptr;
      int i = -1;
      for (int j = 0; j < 7; ++j)
        if (name == kNames[j]) {
          b = j < 4 ? &alpha : &lin;
          i = j < 4 ? j : j - 4;
        }
      if (!b) throw InputError("unknown Hammerstein parameter '" + name + "' (alpha4, alpha3, alpha2, alpha1, M, C, K)");
      if ((o.normalisation == Normalisation::alpha2 && name == "alpha2") || (o.normalisation == Normalisation::mass && name == "M"))
        throw InputError("'" + name + "' is the normalisation (held at 1); choose the other normalisation to set it");
      b->value[i] = v;
      if (fix) b->fixed[i] = 1;
    }
  };
  set(o.init, false);
  set(o.fixed, true);
  for (int i = 0; i < 3; ++i) lin.scale[i] = std::abs(lin.value[i]) > 0 ? std::abs(lin.value[i]) : 1.0;

  const double s_y = std::sqrt(sy / n_d) + 1e-12, s_dy = std::sqrt(sdy / n_d) + 1e-12;
  std::vector<std::unique_ptr<detail::Block>> z0s;
  std::vector<detail::Block*> blocks{&alpha, &lin};
  struct Seg {
    const Part* p;
    std::size_t begin;
    int n;
  };
  std::vector<Seg> segs;
  std::vector<std::size_t> first_seg;
  for (const auto& p : parts) {
    first_seg.push_back(segs.size());
    const std::size_t ns = std::max<std::size_t>(1, p.split / static_cast<std::size_t>(o.segment_samples));
    for (std::size_t s = 0; s < ns; ++s) {
      const std::size_t b = s * p.split / ns, e = (s + 1) * p.split / ns;
      segs.push_back({&p, b, static_cast<int>(e - b)});
      auto z = std::make_unique<detail::Block>();
      z->add("dx_rate0", b > 0 ? (p.y[b] - p.y[b - 1]) / p.dt : 0.0, s_dy, lu + "/s");
      z->add("dx0", p.y[b], s_y, lu);
      z->report = false;
      blocks.push_back(z.get());
      z0s.push_back(std::move(z));
    }
  }
  ceres::Problem problem;
  detail::prepare(problem, blocks);
  std::size_t n_data = 0;
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const bool next = s + 1 < segs.size() && segs[s + 1].p == segs[s].p;
    auto* cf = new Segment(segs[s].p->u.data() + segs[s].begin, segs[s].p->y.data() + segs[s].begin, segs[s].n,
                           segs[s].p->dt, next, o.continuity_weight, alpha.scale.data(), lin.scale.data(),
                           z0s[s]->scale.data());
    std::vector<double*> pb{alpha.scaled.data(), lin.scaled.data(), z0s[s]->scaled.data()};
    if (next) pb.push_back(z0s[s + 1]->scaled.data());
    problem.AddResidualBlock(cf, detail::make_loss(o.control), pb);
    n_data += static_cast<std::size_t>(segs[s].n);
  }
  r.model = "hammerstein";
  r.signal = "dx [" + lu + "]";
  detail::solve_and_report(problem, blocks, o.control, n_data, segs.size() > 3, r);
  r.extra.emplace_back("segments", static_cast<double>(segs.size()));

  model::HammersteinParams fit;
  for (int j = 0; j < 4; ++j) fit.alpha[j] = alpha.value[j];
  fit.element = {.m = lin.value[0], .c = lin.value[1], .k = lin.value[2]};
  // A fixed C' or K' < 0 (or a failed solve) leaves an element nobody can build: no trace.
  const bool physical = fit.element.m > 0.0 && fit.element.c >= 0.0 && fit.element.k >= 0.0;
  if (!physical)
    r.warnings.push_back("the fitted element is not physical (M' > 0, C', K' >= 0 are needed): it is not simulated");
  // Free-run simulation over each whole record from its first segment's initial state.
  std::vector<double> ye, me, yv, mv, res;
  for (std::size_t e = 0; e < parts.size(); ++e) {
    const Part& p = parts[e];
    const auto& z = z0s[first_seg[e]]->value;
    const std::vector<double> sim = physical ? model::simulate_hammerstein(fit, p.u, p.dt, z[0], z[1])
                                             : std::vector<double>(p.u.size(), std::nan(""));
    Trace tr{p.file, p.t, p.y, sim, p.split};
    for (std::size_t k = 0; k < sim.size(); ++k) {
      (k < p.split ? ye : yv).push_back(p.y[k]);
      (k < p.split ? me : mv).push_back(sim[k]);
      if (k < p.split) res.push_back(p.y[k] - sim[k]);
    }
    r.traces.push_back(std::move(tr));
  }
  set_fit_quality(r, ye, me, yv, mv, res, o.control.acf_lags);
  double fmin = 1e300, fmax = -1e300;
  for (const auto& p : parts)
    for (double f : p.u) {
      fmin = std::min(fmin, f);
      fmax = std::max(fmax, f);
    }
  for (int i = 0; i <= 100; ++i) {
    const double f = fmin + (fmax - fmin) * i / 100.0;
    r.static_curve.emplace_back(f, model::static_map(fit.alpha, f));
  }
  r.static_x = "F_e [N]";
  r.static_y = "V_e [N]";
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace pneuma::ident
