#pragma once
// Hourglass damping of the dual scheme (HourglassParams). The linear fit at
// a stress point s leaves a residual at each velocity neighbour j,
//   r_sj = u_j - u_s - L_s x_sj ,
// which on a four- (2-D) or eight-point (3-D) cell is exactly the
// hourglass pattern that neither the fitted gradient nor Q sees (METHOD.md
// 4.5). The damping pushes each neighbour against its residual,
//   F_sj = -m_s nu_s w^_j r_sj ,  nu_s = (linear c_s + quadratic |r|_s) / l_s ,
// with w^ the fit's weights normalised to sum 1, |r|_s their w^-mean
// residual and l_s the mean neighbour distance. The residual of a weighted
// least-squares fit is orthogonal to its basis: sum_j w_j r_sj = 0 and
// sum_j w_j r_sj x_sj^T = 0. So the forces of one stress point have no net
// momentum nor moment, a linear field feels nothing, and the work they do,
// -m_s nu_s sum_j w^_j |r_sj|^2, is given to s as heat: total energy is
// kept exactly. Mirror images (stress points on symmetry planes) pass
// their force, reflected, to the real point.
//
// The forces are summed per velocity point over the transpose of the
// augmented stress -> velocity list (mirror_transpose.hpp's
// add_entry_acceleration with edge_force), in a fixed order, so the result
// does not depend on the thread count.
//
// The damping is explicit, so it has a stable step of its own
// (HourglassStepLimit), which the stepper takes beside (V9): a large
// coefficient shortens the step instead of making the pattern grow.

#include <hullpoint/core/kokkos_compat.hpp>
#include <hullpoint/core/neighbor_list.hpp>
#include <hullpoint/core/views.hpp>
#include <hullpoint/kernels/detail/mirror_transpose.hpp>
#include <hullpoint/kernels/detail/symmetry_mirrors.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>
#include <hullpoint/kernels/mls_weights.hpp>

#include <string>

namespace hullpoint::detail {

template <class Mem>
struct HourglassWork {
  VectorView<Mem> edge_force;   // per entry of the augmented list, (nnz, dim)
  ScalarView<Mem> edge_damping;  // per entry: the fit's weight in pass 1, then m_s nu_s w^ (F = -that r)
  ScalarView<Mem> heat;         // per stress point: the work rate given as heat
};

// Per stress point: the residual forces on its (augmented) neighbours and
// the heat. L is the MLS gradient through u_s (in-plane part, a * dim + b).
template <int Dim, class ExecSpace, class Mem, class SX, class US, class L, class C, class MS>
void hourglass_forces(const ExecSpace& space, const SX& sx, const US& us, const L& grad, const C& c, const MS& ms,
                      const SymmetryMirrors<Mem>& m, const MlsParams& mls, const HourglassParams& hg,
                      HourglassWork<Mem>& w) {
  const int nnz = m.list.nnz(), n_s = m.list.size();
  const std::string l = "hullpoint::dual_hydro::hourglass";
  if (w.edge_force.extent(0) != static_cast<std::size_t>(nnz)) {
    w.edge_force = VectorView<Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::edge_force"), nnz,
                                   m.x.extent(1));
    w.edge_damping =
        ScalarView<Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, l + "::edge_damping"), nnz);
  }
  if (w.heat.extent(0) != static_cast<std::size_t>(n_s)) w.heat = ScalarView<Mem>(l + "::heat", n_s);
  const auto off = m.list.offsets, idx = m.list.indices;
  const auto vx = m.x, vu = m.u, force = w.edge_force;
  const auto heat = w.heat, damping = w.edge_damping;
  const double tol2 = mls.coincident_tolerance * mls.coincident_tolerance;
  Kokkos::parallel_for(
      "hullpoint::dual_hydro::hourglass::forces", Kokkos::RangePolicy<ExecSpace>(space, 0, m.list.size()),
      KOKKOS_LAMBDA(int s) {
        double r2_max = 0.0, l_sum = 0.0;
        for (int k = off(s); k < off(s + 1); ++k) {
          double r2 = 0.0;
          for (int a = 0; a < Dim; ++a) r2 += (vx(idx(k), a) - sx(s, a)) * (vx(idx(k), a) - sx(s, a));
          r2_max = math::max(r2_max, r2);
          l_sum += math::sqrt(r2);
        }
        // Pass 1: weights and residuals' weighted mean square.
        double w_sum = 0.0, res2 = 0.0;
        for (int k = off(s); k < off(s + 1); ++k) {
          double x[Dim], r[Dim], r2 = 0.0;
          for (int a = 0; a < Dim; ++a) {
            x[a] = vx(idx(k), a) - sx(s, a);
            r2 += x[a] * x[a];
          }
          const double q2 = r2_max > 0.0 ? r2 / r2_max : 0.0;
          const double wk = q2 > tol2 ? mls_weight(mls.weight, mls.kernel_support, q2) : 0.0;
          double rr = 0.0;
          for (int a = 0; a < Dim; ++a) {
            r[a] = vu(idx(k), a) - us(s, a);
            for (int b = 0; b < Dim; ++b) r[a] -= grad(s, a * Dim + b) * x[b];
            rr += r[a] * r[a];
            force(k, a) = r[a];  // the residual, scaled in pass 2
          }
          damping(k) = wk;  // the weight until pass 2
          w_sum += wk;
          res2 += wk * rr;
        }
        const int n = off(s + 1) - off(s);
        const double ell = n > 0 ? l_sum / n : 0.0;
        double nu = 0.0;
        if (w_sum > 0.0 && ell > 0.0) {
          res2 /= w_sum;
          nu = (hg.linear * c(s) + hg.quadratic * math::sqrt(res2)) / ell;
        }
        // Pass 2: F = -m nu w^ r, with the weights of pass 1.
        const double coefficient = w_sum > 0.0 ? ms(s) * nu / w_sum : 0.0;
        for (int k = off(s); k < off(s + 1); ++k) {
          damping(k) *= coefficient;
          for (int a = 0; a < Dim; ++a) force(k, a) *= -damping(k);
        }
        heat(s) = nu * res2;  // per unit mass of s
      });
}

// The stable step of the damping at each velocity point j, for
// smallest_limit_point and a Min reduction: Heun's predictor-corrector damps
// du/dt = -nu u only while nu dt <= 2, and j's rate nu_j is the sum of its
// entries' m_s nu_s w^ over m_j. That rate is exact for the hourglass
// pattern, which the fits do not see (its residual is the pattern itself);
// other patterns leave smaller residuals and decay more slowly. cfl keeps
// the margin that (V9) keeps: dt_j = 2 cfl / nu_j. Reads the work of the
// last hourglass_forces.
template <class Mem, class MV>
struct HourglassStepLimit {
  Kokkos::View<int*, Mem> t_off, t_entry;
  ScalarView<Mem> damping;
  MV mv;
  double cfl;

  KOKKOS_INLINE_FUNCTION void operator()(int j, double& dt) const {
    double mass_rate = 0.0;  // m_j nu_j
    for (int p = t_off(j); p < t_off(j + 1); ++p) mass_rate += damping(t_entry(p));
    if (mass_rate > 0.0 && mv(j) > 0.0) dt = math::min(dt, 2.0 * cfl * mv(j) / mass_rate);
  }
};

template <class Mem, class MV>
HourglassStepLimit<Mem, MV> hourglass_step_limit(const MirrorTranspose<Mem>& t, const HourglassWork<Mem>& w,
                                                 const MV& mv, double cfl) {
  return HourglassStepLimit<Mem, MV>{t.t_off, t.t_entry, w.edge_damping, mv, cfl};
}

}  // namespace hullpoint::detail
