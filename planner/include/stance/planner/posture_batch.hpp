#pragma once
/// @file
/// Many independent posture generations spread over threads: candidate contact sets
/// scored in bulk, a plan's transitions generated again under other settings, or the
/// generator's throughput on a scenario's requests (bench_planner).
#include <vector>

#include "stance/planner/thread_pool.hpp"

#include "stance/planner/posture_generator.hpp"

namespace stance::planner {

/// Result k answers requests[k], bit for bit what PostureGenerator(scene, settings)
/// .generate(requests[k]) returns, for any thread count (each worker owns a generator
/// and a generation depends on its request alone). threads: 0 for every core; a
/// negative count throws std::invalid_argument. A request's criterion is shared by the
/// workers: its value and gradient must be safe to call concurrently (GuidePotential's
/// are). An exception inside one generation becomes that result's Failed status and
/// message; the others still run. The workers come from `pool` (nullptr: the
/// process's, thread_pool.hpp).
std::vector<PostureResult> generatePostures(const Scene& scene, const PostureSettings& settings,
                                            const std::vector<PostureRequest>& requests, int threads = 0,
                                            ThreadPool* pool = nullptr);

}  // namespace stance::planner
