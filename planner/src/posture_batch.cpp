#include "stance/planner/posture_batch.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "job_queue.hpp"

namespace stance::planner {

std::vector<PostureResult> generatePostures(const Scene& scene, const PostureSettings& settings,
                                            const std::vector<PostureRequest>& requests, int threads,
                                            ThreadPool* pool) {
  if (threads < 0)
    throw std::invalid_argument("generatePostures: " + std::to_string(threads) +
                                " threads requested; expected a positive count, or 0 for every core");
  std::vector<PostureResult> results(requests.size());
  if (requests.empty()) return results;
  const int workers = std::min(detail::threadCount(threads), static_cast<int>(requests.size()));
  std::vector<PostureGenerator> generators;
  generators.reserve(static_cast<std::size_t>(workers));  // never moved: Eigen's LLT inside
  for (int w = 0; w < workers; ++w) generators.emplace_back(scene, settings);

  detail::JobQueue queue(workers, nullptr, pool);
  std::vector<int> tickets;
  tickets.reserve(requests.size());
  for (std::size_t k = 0; k < requests.size(); ++k) {
    tickets.push_back(queue.submit(
        [&, k](int worker) {
          try {
            results[k] = generators[static_cast<std::size_t>(worker)].generate(requests[k]);
          } catch (const std::exception& e) {
            results[k] = PostureResult{};
            results[k].status = PostureStatus::Failed;
            results[k].message = e.what();
          }
        },
        false));
  }
  queue.wait(tickets, nullptr);
  return results;
}

}  // namespace stance::planner
