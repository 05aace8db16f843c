// merge/error_trade_internal.hpp — the fixed-count trades of the error objective (error_trade.cpp,
// docs/error-mesh.md#fixed-count-trades). Private to src/merge.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/coverage.hpp"

#include <cstddef>

namespace ccm::merge_detail {

/// At a fixed face count, trades the cheapest admissible merge of two adjacent faces for the
/// best split of a face along a chord, while that lowers RE with mean colours (split gain >
/// merge cost, both exact from the moments of `moments`), at most `max_trades` times. Every
/// face stays strictly convex (exact orient2d) with its angles ≥ min(min_angle_deg, as before),
/// no constrained edge is removed, the face count and the vertices do not change.
/// Deterministic. `trades` gets the number of trades made.
/// Errors: invalid_argument (empty `moments`, bad indices, faces of < 3 vertices); `mesh` is
/// then unchanged.
Status trade_merges_for_splits(PolygonMesh& mesh, PolygonMoments& moments, double min_angle_deg,
                               std::size_t max_trades, std::size_t& trades);

}  // namespace ccm::merge_detail
