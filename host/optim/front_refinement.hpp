#pragma once
// Local refinement of an archived front: rounds of Gaussian perturbations of the archive's own
// members, each child offered back to the archive. NSGA-II spreads its evaluations over the whole
// population, most of which is dominated once the front has formed; perturbing the non-dominated
// members directly spends them where the front is, and clipping to the box lands children on
// the bounds, where the AVR front's high-crossover end lies (kd and mu at their upper bounds).
//
// Round r of R (r = 0 .. R-1) perturbs one variable of each child, drawn at random, by
// sigma_r * (upper - lower) * N(0, 1), sigma_r geometric from sigma_start to sigma_end, then clips
// to the box. A share `ends_share` of
// each round's children have one of the front's ends as parent (the member best in objective m,
// m cycled): the ends bound the hypervolume and the crowding distance keeps only one member there,
// so uniform parent choice would give them one child per round. The other children have the
// archive members as parents in admission order, cycled, so that every part of the front gets its
// share. All draws happen on the calling thread in a fixed order.
//
// Relative steps: with probability `relative_share` a step that is not a boundary mutation scales
// the variable by exp(10 sigma_r N(0, 1)) instead of adding sigma_r (upper - lower) N(0, 1). Where a
// front lives at a small fraction of its variable's range (the deployed FOPID's kd near 0.05 of a
// [0, 10] box) an additive step of even 0.2 % of the range is too coarse to follow it.
//
// Extension: with probability `extension_share` an end's child is not a one-variable step but an
// extrapolation beyond the end along the front, x_end + t (x_end - x_near) with t uniform in
// (0, 2] and x_near one of the three members nearest the end in normalised objective space, clipped
// to the box. Where the front's end lies on a bound and a constraint at once (the AVR FOPID's
// high-crossover end: kd and mu at their bounds, the gain margin at its floor), a step in one
// variable leaves the feasible set; the front's own direction keeps the others in step.
//
// Gap children: with probability `gap_share` the parent of a child that is not an end's is an
// edge of a gap of a two-objective front: neighbours along f1 drawn with probability
// proportional to the rectangle between them (|f1_b - f1_a| |f2_b - f2_a|, which bounds the
// hypervolume missed there), then one of the two. Members in admission order give a stretch held
// by few members few children, exactly where the front is sparse. Ignored with other objective
// counts.
//
// Repair: a share `repair_share` of each round's evaluations (taken from its children, so a round
// costs at most `children_per_round`) goes to line searches from the children that a
// one-variable step made infeasible, each along one other variable drawn at random. The search
// starts with the child's own step (as a fraction of the range) in a random direction; a step that
// lowers the violation is kept and doubled, a failure reverses it (at the same size the first
// time, halved after that), at most six steps; every point is offered to the archive. Where the
// feasible set is a thin sheet through the parent (the AVR FOPID's tail, where kp has to rise with
// kd) a step in one variable leaves it and one in another brings it back; comparing violations
// compares the distance to the sheet as long as the violation's discrete parts (an unstable loop's
// 1 + right-half-plane poles) stay the same along the search. With `repair_edge_steps` N > 0, a
// search that reaches a feasible point first bisects N times between it and the last infeasible
// one, along the same variable, and ends on the feasible end: where the front lies on the
// constraint itself (the deployed FOPID's tail on the noise cap, kd and mu in step) the search ends
// on it, not a doubled step inside it. A search that ends on a feasible
// point the archive admits continues along the sheet (predictor-corrector continuation): the next
// point is the last one plus the secant from the previous point on the sheet (the parent first),
// corrected by a new line search along the same variable when it is infeasible, up to eight
// times. Along the FOPID's tail the secant carries kp's rise with kd, so one search walks where
// one-variable steps would each have to be repaired from scratch.
//
// Bisection: a share `bisect_share` of each round's evaluations (also taken from its children),
// and what the repair left of its own share, goes to bisections between the children a
// one-variable step or a boundary mutation made infeasible and their parents, along the variable
// that moved: `bisect_steps` probes each (default 6), keeping the feasible end, so a search ends
// within 2^-bisect_steps of the step from the feasible set's edge. Where the front's points are
// folds (the deployed FOPID's highest phase margins, where |L| just touches 0 dB and the phase
// margin falls with the square root of the distance from that edge) each probe gains less than
// on a smooth edge; 12 and 6 probes tie there (alternatives table in host/tune/README.md).
// Searches start from eligible
// children in random order, one batch per probe; every probe is offered to the archive. Where a
// front's stretch ends on such an edge (the AVR PID's branch that starts where kp = ki = 0 and kd
// just gives the loop a gain crossover, the phase margin rising steeply towards it), one-variable
// steps from its members overshoot it as often as they approach it; the bisection turns each
// overshoot into a point at the edge.
#include <cstddef>
#include <functional>

#include "host/optim/archive.hpp"
#include "host/optim/problem.hpp"
#include "host/optim/random_source.hpp"
#include "host/optim/thread_pool.hpp"

namespace fopid::optim {

struct FrontRefinementOptions {
  std::size_t rounds = 0;  // 0: no refinement
  std::size_t children_per_round = 200;
  double sigma_start = 0.05;  // fraction of each variable's box width
  double sigma_end = 0.002;
  double ends_share = 0.5;
  double boundary_probability = 0.1;
  double extension_share = 0.0;
  double relative_share = 0.0;
  double repair_share = 0.0;
  double gap_share = 0.0;
  double bisect_share = 0.0;  // repair_share + bisect_share < 1
  std::size_t bisect_steps = 6;       // 1 .. 52 (2^-52 of a step is a double's resolution)
  std::size_t repair_edge_steps = 0;  // 0 .. 52
};

// Throws hosted::InputError naming the field (refinement.sigma_start, refinement.ends_share, ...).
void validate(const FrontRefinementOptions& options);

// Called after every round with the round number (1-based) and the evaluations of that round.
using RefinementObserver = std::function<void(std::size_t round, std::size_t evaluations)>;

// Returns the number of evaluations. Does nothing when the archive is empty.
std::size_t refine_front(const Problem& problem, ParetoArchive& archive, const FrontRefinementOptions& options,
                         RandomSource& rng, ThreadPool& pool, const RefinementObserver& observer = {});

}  // namespace fopid::optim
