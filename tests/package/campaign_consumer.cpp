// An outside program that uses gouge::campaign through the installed CMake package: it parses the
// miniature campaign and checks its four runs (the campaign target brings the experiment with it).
#include <gouge/campaign/campaign.hpp>

#include <cstdio>

int main() {
  const auto c = gouge::campaign::parse_campaign(gouge::campaign::example_campaign_text(), "example", ".");
  std::printf("gouge::campaign: %zu runs, first %s\n", c.runs.size(), c.runs.front().id.c_str());
  return c.runs.size() == 4 && c.runs.front().config.sample.nx == 8 ? 0 : 1;
}
