// wbgrasp: the optimization module (thesis 6.6, 7.1, 7.4): models of the Optimizer concept
// (concepts/optimizer.hpp) that minimise a cost over a box-bounded vector: NloptMinimizer (NLopt's
// SLSQP, L-BFGS, Nelder-Mead, BOBYQA) and SimulatedAnnealer, with the generic `anneal` under it.
#pragma once

#include "wbgrasp/concepts/optimizer.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"
#include "wbgrasp/optimization/simulated_annealing.hpp"
