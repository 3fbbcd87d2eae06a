#pragma once
// What `evaluate --approx discrete` and `emit` print about a deployed controller.
#include <string>

#include "host/realize/evaluate_discrete.hpp"

namespace fopid::cli {

// Text and JSON blocks describing a discrete evaluation (margins, stability, accuracy).
std::string discrete_text(const realize::DiscreteEvaluation& ev, const realize::DiscreteOptions& o);
nlohmann::json discrete_json(const realize::DiscreteEvaluation& ev, const realize::DiscreteOptions& o);

// The whole `evaluate --approx discrete` report for one design (text, or JSON when `json`).
std::string discrete_report(const design::FopidGains& gains, const design::AvrPlantParams& plant,
                            const design::EvalOptions& options, const realize::DiscreteOptions& discrete,
                            bool json);

}  // namespace fopid::cli
