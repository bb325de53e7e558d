// Pieces shared by the drogue pipelines' configuration: the Sec. 3.4 estimator settings, checked
// numbers and entity references.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>

#include <string>
#include <vector>

#include "engine/params.h"
#include "engine/scenario.h"
#include "perception/drogue_centre.h"
#include "pipelines/catch_criteria.h"

namespace vtr {

/// The Sec. 3.4 estimator settings of a `perception:` mapping (seed 000).
void visit_params(ParamVisitor& v, DrogueCentreParams& p);

/// The AARD catch criteria of a `catch:` mapping (seed 000 Sec. 3.6).
void visit_params(ParamVisitor& v, CatchCriteriaParams& p);

/// Outer diameter of a mock_drogue, ma3_drogue or hose_drogue entity, metres.
double drogue_outer_diameter_m(const EntitySpec& drogue);

/// Mean of a sample; 0 for an empty one.
double mean_of(const std::vector<double>& values);
/// The q-quantile (0 < q <= 1; nearest rank: the ceil(q n)-th smallest) of a sample; 0 for an
/// empty one.
double percentile_of(std::vector<double> values, double q);
/// 95th percentile (nearest rank) of a sample; 0 for an empty one.
double p95_of(std::vector<double> values);
/// The value as JSON, or null when unset.
nlohmann::json number_or_null(const std::optional<double>& value);

}  // namespace vtr
