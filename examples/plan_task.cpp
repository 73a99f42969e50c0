// The plan task in one call, as the command line runs it: a request in, a result with its status and JSON out.
#include <cstdio>
#include <hsig/tasks/plan.hpp>

int main() {
  hsig::tasks::PlanRequest request;  // no map: the embedded 200 x 200 demo, start (10, 100), goal (190, 100)
  request.classes = 4;
  const hsig::tasks::PlanResult result = hsig::tasks::plan(request);
  std::printf("%s\n", hsig::tasks::plan_json(result)["classes"][0]["signature"].dump().c_str());
  for (const auto& c : result.classes) std::printf("class %zu: cost %.3f\n", c.rank, c.cost);
  return result.status == 0 && result.classes.size() == 4 ? 0 : 1;
}
