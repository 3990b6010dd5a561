// wbgrasp::simbody, C++17 backend: CPodesStepper (cpodes_stepper.hpp).
#include "cpodes_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wbgrasp::simbody::bridge::detail {

using namespace SimTK;

/// CPodes' callbacks: the right-hand side ydot = f(t, y) and the projection onto |quaternion| = 1.
class CPodesStepper::Rhs : public CPodesSystem {
 public:
  explicit Rhs(CPodesStepper& owner) : owner_(owner) {}

  int explicitODE(Real t, const Vector& y, Vector& ydot) const override {
    State& s = owner_.state_;
    try {
      if (s.getTime() != t) s.updTime() = t;
      write(s, y);
      owner_.system_.realize(s, Stage::Acceleration);
    } catch (...) {
      return CPodes::RecoverableError;  // CPodes retries with a smaller step
    }
    ++owner_.evaluations_;
    ydot = s.getYDot();
    return CPodes::Success;
  }

  int project(Real t, const Vector& y, Vector& correction, Real, Vector&) const override {
    State& s = owner_.state_;
    try {
      s.updTime() = t;
      s.updY() = y;
      owner_.system_.realize(s, Stage::Time);
      owner_.system_.projectQ(s, 1e-12);
    } catch (...) {
      return CPodes::RecoverableError;
    }
    correction = s.getY() - y;
    return CPodes::Success;
  }

 private:
  /// y into the state, touching as little as possible: when q is bitwise the state's (a Jacobian
  /// column that perturbs a u, a Newton iteration that moved only u) only u and z are written, and
  /// the Position cache stays valid.
  static void write(State& s, const Vector& y) {
    const int nq = s.getNQ(), nu = s.getNU(), nz = s.getNZ();
    const Vector& q = s.getQ();
    for (int i = 0; i < nq; ++i)
      if (q[i] != y[i]) {
        s.updY() = y;
        return;
      }
    const Vector& u = s.getU();
    for (int i = 0; i < nu; ++i)
      if (u[i] != y[nq + i]) {
        s.updU() = y(nq, nu);
        break;
      }
    if (nz > 0) s.updZ() = y(nq + nu, nz);
  }

  CPodesStepper& owner_;
};

CPodesStepper::CPodesStepper(const MultibodySystem& system, const Settings& settings)
    : system_(system), settings_(settings), rhs_(std::make_unique<Rhs>(*this)) {}

CPodesStepper::~CPodesStepper() = default;

void CPodesStepper::initialize(const State& s) {
  if (cpodes_) read_cpodes_counts(before_);
  interpolated_ = false;
  state_ = s;
  system_.realize(state_, Stage::Time);
  system_.projectQ(state_, 1e-12);
  system_.realize(state_, Stage::Acceleration);
  ++evaluations_;
  const int ny = state_.getNY();
  y_.resize(ny);
  ydot_.resize(ny);
  // a fresh CPodes each time: its counters, history and Jacobian start again
  cpodes_ = std::make_unique<CPodes>(CPodes::ExplicitODE, CPodes::BDF, CPodes::Newton);
  Real absolute = settings_.accuracy / 10;  // as CPodesIntegrator
  if (cpodes_->init(*rhs_, state_.getTime(), Vector(state_.getY()), Vector(state_.getYDot()), CPodes::ScalarScalar,
                    settings_.accuracy, &absolute) != CPodes::Success)
    throw std::runtime_error("CPodesStepper: CPodes did not initialize at t = " + std::to_string(state_.getTime()));
  cpodes_->lapackDense(ny);
  cpodes_->setNonlinConvCoef(settings_.newton_coefficient);
  cpodes_->setMaxNonlinIters(settings_.newton_iterations);
  cpodes_->setMaxNumSteps(settings_.internal_step_limit);
  if (settings_.max_step > 0) cpodes_->setMaxStep(settings_.max_step);
  cpodes_->projDefine();
  cpodes_->rootInit(0);
}

void CPodesStepper::step(double t_report) {
  if (!cpodes_) throw std::logic_error("CPodesStepper::step before initialize");
  if (!(t_report > time())) throw std::invalid_argument("CPodesStepper::step: report time not after the present time");
  if (state_.getTime() < t_report) {
    advance(t_report);
    interpolated_ = false;
    if (state_.getTime() <= t_report) return;
  }
  // the last step passed the report time: the state there from CPodes' interpolating polynomial,
  // with the advanced step's discrete variables
  report_ = state_;
  if (cpodes_->getDky(t_report, 0, y_) != CPodes::Success)
    throw std::runtime_error("CPodesStepper: no interpolation at t = " + std::to_string(t_report));
  report_.updTime() = t_report;
  report_.updY() = y_;
  system_.realize(report_, Stage::Acceleration);
  ++evaluations_;
  interpolated_ = true;
}

void CPodesStepper::advance(double t_report) {
  const double t0 = state_.getTime();
  // The accepted state realized (after invalidate_dynamics its forces are recomputed here), then
  // its auto-update discrete variables take the values computed at it.
  system_.realize(state_, Stage::Acceleration);
  state_.autoUpdateDiscreteVariables();
  // to restore when CPodes fails: its trial states were written into this state (the discrete
  // variables are the accepted ones already; trials write only their update values)
  y_accepted_ = state_.getY();
  Real t_ret = t0;
  // with interpolation CPodes steps freely (step() interpolates back); without, it stops at t_report
  if (!settings_.interpolate) cpodes_->setStopTime(t_report);
  // CPodes' own test for a first step's report time within rounding of the start (|tout - t0| <
  // 2 uround max(|t0|, |tout|)), made here so that CPodes does not print its error for it
  const bool too_close =
      t_report - t0 < 4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t0), std::abs(t_report));
  const int result = too_close ? CPodes::TooClose
                               : cpodes_->step(t_report, &t_ret, y_, ydot_,
                                               settings_.interpolate ? CPodes::OneStep : CPodes::OneStepTstop);
  if (result == CPodes::TooClose) {
    // a report time within rounding of the present one: time advances, the state does not
    state_.updTime() = t_report;
    state_.updY() = y_accepted_;
    system_.realize(state_, Stage::Acceleration);
    ++evaluations_;
    return;
  }
  if (result < 0) {
    state_.updTime() = t0;
    state_.updY() = y_accepted_;
    system_.realize(state_, Stage::Acceleration);
    throw std::runtime_error("CPodes step failed at t = " + std::to_string(t0) + " s (flag " + std::to_string(result) +
                             ")");
  }
  state_.updTime() = t_ret;
  state_.updY() = y_;
  system_.realize(state_, Stage::Acceleration);
  ++evaluations_;
}

void CPodesStepper::invalidate_dynamics() {
  state_.invalidateAllCacheAtOrAbove(Stage::Dynamics);
  if (interpolated_) report_.invalidateAllCacheAtOrAbove(Stage::Dynamics);
}

void CPodesStepper::read_cpodes_counts(StepperCounts& into) const {
  int v = 0;
  cpodes_->getNumSteps(&v);
  into.steps += v;
  cpodes_->getNumErrTestFails(&v);
  into.error_test_failures += v;
  cpodes_->getNumNonlinSolvConvFails(&v);
  into.convergence_failures += v;
  // CPodes' dense solver leaves its Jacobian count unset until its first setup
  int setups = 0;
  cpodes_->getNumLinSolvSetups(&setups);
  v = 0;
  if (setups > 0) cpodes_->dlsGetNumJacEvals(&v);
  into.jacobians += v;
}

StepperCounts CPodesStepper::counts() const {
  StepperCounts c = before_;
  if (cpodes_) read_cpodes_counts(c);
  c.evaluations = evaluations_;
  return c;
}

}  // namespace wbgrasp::simbody::bridge::detail
