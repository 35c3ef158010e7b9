// The report page's script: unpacks the replay data (host/report/packed.h), draws the map's
// paths, failure marks and links from it, and animates the agents, the links and the Gantt
// cursor along the time slider; marks show near the replay time (fading over a window) or for
// the whole run, filtered by kind and by agent. Plain JavaScript, nothing fetched.
#pragma once

namespace couplet::report {

[[nodiscard]] const char* replay_script();

}  // namespace couplet::report
