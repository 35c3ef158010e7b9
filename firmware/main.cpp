// `couplet-agent`: the per-robot runtime. Boots from the deployment record baked into this binary
// (validates it and every model image, loads its own model into static storage, plans), then
// connects to its peers and the host and runs the collaboration loop until the host says Stop.
// It never throws; a refusal at boot is one line on stderr and exit code 2.
#include <signal.h>
#include <sys/resource.h>

#include <bitset>
#include <boost/asio/io_context.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "couplet/version.h"
#include "firmware/app/alloc_count.h"
#include "firmware/boot/boot.h"
#include "firmware/boot/embedded.h"
#include "firmware/info/allocations.h"
#include "firmware/info/footprint.h"
#include "firmware/net/endpoint.h"
#include "firmware/net/node.h"
#include "firmware/net/runtime.h"
#include "shared/core/capacity.h"
#include "shared/wire/frame.h"
#include "shared/wire/handshake.h"

namespace {

using namespace couplet;
using namespace couplet::firmware;

// Declared first so it is destroyed last: the node's sockets and timer need it to the end.
std::optional<boost::asio::io_context> g_io;
net::Node g_node;
net::Runtime g_runtime;

void register_static_blocks() {
  register_footprint("deployment block", deploy::kBlockBytes);
  register_footprint("model store", sizeof(model::ModelStore<>));
  register_footprint("planner storage", sizeof(planner::PlannerStorage<kMaxProductStates>));
  register_footprint("agent core", sizeof(AgentCore));
  register_footprint("union model", sizeof(model::UnionStore<>));
  register_footprint("inherited model", sizeof(InheritedModelStore));
  register_footprint("team tables",
                     kMaxAgents * sizeof(std::uint8_t) + kMaxPropositions * sizeof(std::uint64_t));
  register_footprint("peer links", net::Node::pool_bytes());
  register_footprint("host link", net::Node::host_link_bytes());
  register_footprint("network shell (other)",
                     sizeof(net::Node) - net::Node::pool_bytes() - net::Node::host_link_bytes());
  register_footprint("runtime (inbox)", sizeof(net::Runtime));
}

void print_usage() {
  std::printf(
      "usage: couplet-agent [--info | --version | --help]\n"
      "       couplet-agent --restart --at REGION [--dead LIST]\n"
      "\n"
      "Runs this robot's part of a couplet deployment: the model, identity, peer table and key\n"
      "are embedded in the binary by `couplet deploy`. Without options it boots, connects to its\n"
      "peers and to the host named in the record, and runs until the host sends Stop.\n"
      "\n"
      "  --info     identity, model sizes, capacities and the static memory footprint\n"
      "  --restart  this boot follows a crash: resume the own task where the robot stands and\n"
      "             announce Return to the team (the host passes the other two options)\n"
      "  --at REGION  the global region index the robot stands at (with --restart)\n"
      "  --dead LIST  comma-separated agent indices that are down; the mesh is complete\n"
      "             without them\n"
      "  --boot-timeout SECONDS  exit (code 6) when the mesh and the host link are not complete\n"
      "             within this time (default 30 s + 0.1 s per agent; `couplet run` passes its "
      "own)\n"
      "  --version  the version of this runtime\n"
      "  --help     this text\n"
      "\n"
      "exit codes: 0 stopped by the host, 2 refused at boot (invalid record or image, bad usage),\n"
      "3 lost the host during the run, 4 cannot listen on its port, 5 the agent core failed\n"
      "during the run (the log and a fault trace say what and where), 6 no complete boot within\n"
      "the boot bound\n");
}

int refuse(const BootMessage& msg) {
  std::fprintf(stderr, "couplet-agent: %s\n", msg.text);
  return net::kExitBadImage;
}

// Public keys by fingerprint only (wire::fingerprint); the secret key is never printed.
void print_keys(const deploy::DeploymentView& d) {
  wire::PublicKey own, host;
  std::memcpy(own.bytes.data(), d.public_key(d.self()).data(), deploy::kKeyBytes);
  std::memcpy(host.bytes.data(), d.host_public_key().data(), deploy::kKeyBytes);
  std::size_t revoked = 0;
  for (std::size_t a = 0; a < d.agent_count(); ++a) revoked += d.revoked(a) ? 1 : 0;
  std::printf("key: %s (X25519 public key, BLAKE2b fingerprint), host key %s, %zu revoked peer%s\n",
              wire::fingerprint(own).data(), wire::fingerprint(host).data(), revoked,
              revoked == 1 ? "" : "s");
}

// A record endpoint as "host:port", an IPv6 address in brackets.
void record_endpoint(const char* host, std::uint16_t port, char* out, std::size_t out_bytes) {
  const int len = static_cast<int>(strnlen(host, deploy::kHostBytes));
  const bool v6 = std::memchr(host, ':', static_cast<std::size_t>(len)) != nullptr;
  std::snprintf(out, out_bytes, v6 ? "[%.*s]:%u" : "%.*s:%u", len, host,
                static_cast<unsigned>(port));
}

int print_info() {
  std::printf("couplet-agent %s\n", kVersion);
  if (wire::init() != Status::kOk) {
    std::fprintf(stderr, "couplet-agent: cannot initialise libsodium\n");
    return net::kExitBadImage;
  }
  register_static_blocks();
  BootInfo info;
  BootMessage msg;
  const Status st = boot_agent(embedded_record(), false, info, msg);
  if (st == Status::kNotFound && std::strncmp(msg.text, "no deployment", 13) == 0) {
    std::printf("identity: none (not deployed; build agents with couplet deploy)\n");
  } else if (st != Status::kOk) {
    return refuse(msg);
  } else {
    const auto d = *load_embedded();
    const auto& me = d.peer(d.self());
    const auto id = deploy::name_view(me.id, deploy::kNameBytes);
    const auto group = deploy::name_view(d.group(me.group).name, deploy::kNameBytes);
    const auto& h = d.header();
    char own[deploy::kHostBytes + 16];
    char control[deploy::kHostBytes + 16];
    record_endpoint(me.host, me.port, own, sizeof own);
    record_endpoint(h.control_host, h.control_port, control, sizeof control);
    std::printf("identity: %.*s (agent %u of %u), group %.*s, listens on %s\n",
                static_cast<int>(id.size()), id.data(), d.self(), d.agent_count(),
                static_cast<int>(group.size()), group.data(), own);
    std::printf("host: %s, tick %.3g s, horizon %.3g s, ultimate time %.3g s\n",
                h.control_port != 0 ? control : "none", h.tick, h.horizon, h.ultimate_time);
    std::printf("peers: %u (names resolve at boot)\n", static_cast<unsigned>(d.agent_count()));
    for (std::uint16_t a = 0; a < d.agent_count(); ++a) {
      const auto& p = d.peer(a);
      const auto pid = deploy::name_view(p.id, deploy::kNameBytes);
      const auto pgroup = deploy::name_view(d.group(p.group).name, deploy::kNameBytes);
      char at[deploy::kHostBytes + 16];
      record_endpoint(p.host, p.port, at, sizeof at);
      std::printf("  %-24.*s %-48s %.*s%s\n", static_cast<int>(pid.size()), pid.data(), at,
                  static_cast<int>(pgroup.size()), pgroup.data(),
                  a == d.self()  ? " (self)"
                  : d.revoked(a) ? " (revoked)"
                                 : "");
    }
    print_keys(d);
    std::printf(
        "model: %u product states, %u product edges, %u regions, %u Buchi states, %u "
        "requirements, image %u bytes\n",
        info.product_states, info.product_edges, info.regions, info.buchi_states, info.requirements,
        info.image_bytes);
    std::printf("images: %u (all valid)\n", info.images);
  }
  std::printf(
      "capacities: product states %zu, product edges %zu, regions %zu, Buchi states %zu, "
      "agents %zu, plan length %zu, peer links %zu, inbox %zu, outbox %zu, traces/tick %zu, "
      "frame %zu bytes\n",
      kMaxProductStates, kMaxProductEdges, kMaxRegions, kMaxBuchiStates, kMaxAgents, kMaxPlanLength,
      net::kPoolLinks, net::kMaxInbox, kMaxOutbox, kMaxTraces, wire::kMaxFrameSize);
  std::printf("static memory:\n");
  for (std::size_t i = 0; i < footprint_count(); ++i) {
    const FootprintEntry e = footprint_entry(i);
    std::printf("  %-24s %10zu bytes\n", e.name, e.bytes);
  }
  const std::size_t total = total_footprint();
  std::printf("  %-24s %10zu bytes (%.2f MiB)\n", "total", total,
              static_cast<double>(total) / (1024.0 * 1024.0));
  std::printf("  %-24s %10zu bytes (%.2f MiB)\n", "budget", kFootprintBudget,
              static_cast<double>(kFootprintBudget) / (1024.0 * 1024.0));
  return 0;
}

void raise_descriptor_limit(std::size_t agents) {
  rlimit lim{};
  if (getrlimit(RLIMIT_NOFILE, &lim) != 0) return;
  const rlim_t need = static_cast<rlim_t>(agents + 2 * net::kMaxPending + 64);
  if (lim.rlim_cur >= need) return;
  lim.rlim_cur = lim.rlim_max == RLIM_INFINITY || lim.rlim_max >= need ? need : lim.rlim_max;
  (void)setrlimit(RLIMIT_NOFILE, &lim);
}

struct Options {
  bool restart = false;
  std::optional<RegionId> at;
  std::bitset<kMaxAgents> dead;
  std::int64_t boot_timeout_ms = 0;  // 0: the runtime's default bound
};

// A decimal number below `limit`, the whole string.
std::optional<unsigned long> number(const char* s, unsigned long limit) {
  if (s == nullptr || *s == '\0') return std::nullopt;
  char* end = nullptr;
  const unsigned long v = std::strtoul(s, &end, 10);
  if (end == s || *end != '\0' || v >= limit || *s == '-') return std::nullopt;
  return v;
}

bool parse_dead(const char* s, std::bitset<kMaxAgents>& out) {
  char item[16];
  while (*s != '\0') {
    std::size_t n = 0;
    while (s[n] != '\0' && s[n] != ',') ++n;
    if (n == 0 || n >= sizeof item) return false;
    std::memcpy(item, s, n);
    item[n] = '\0';
    const auto v = number(item, kMaxAgents);
    if (!v) return false;
    out.set(*v);
    s += n;
    if (*s == ',') ++s;
  }
  return true;
}

int run_agent(const Options& opt) {
  if (wire::init() != Status::kOk) {
    std::fprintf(stderr, "couplet-agent: cannot initialise libsodium\n");
    return net::kExitBadImage;
  }
  BootInfo info;
  BootMessage msg;
  RestartInfo restart;
  restart.down = opt.dead;
  if (opt.at) restart.region = *opt.at;
  if (boot_agent(embedded_record(), true, info, msg, opt.restart ? &restart : nullptr) !=
      Status::kOk)
    return refuse(msg);
  const auto d = *load_embedded();
  raise_descriptor_limit(d.agent_count());
  ::signal(SIGPIPE, SIG_IGN);

  static net::NodeConfig config;
  config.self = d.self();
  config.agent_count = d.agent_count();
  config.absent = opt.dead;
  if (opt.restart) config.hello_flags = wire::kHelloRestarted;
  std::memcpy(config.identity.secret_key.bytes.data(), d.secret_key().data(), deploy::kKeyBytes);
  std::memcpy(config.host_key.bytes.data(), d.host_public_key().data(), deploy::kKeyBytes);
  for (std::uint16_t a = 0; a < d.agent_count(); ++a) {
    std::memcpy(config.peer_keys[a].bytes.data(), d.public_key(a).data(), deploy::kKeyBytes);
    if (d.revoked(a)) config.absent.set(a);  // left out of the deployment: never comes
  }
  config.identity.public_key = config.peer_keys[d.self()];  // boot checked it is the secret's
  // Names resolve here, once, before the runtime starts (heap use is still allowed at boot).
  char why[100];
  for (std::uint16_t a = 0; a < d.agent_count(); ++a) {
    const auto& p = d.peer(a);
    // A revoked agent's entry only needs to be well-formed: its handshakes are refused anyway.
    if (net::resolve_endpoint(p.host, deploy::kHostBytes, p.port, config.peers[a], why,
                              sizeof why) != Status::kOk &&
        !d.revoked(a)) {
      std::snprintf(msg.text, sizeof msg.text, "peer table: agent %u (%.24s): %s", a, p.id, why);
      return refuse(msg);
    }
  }
  const auto& h = d.header();
  if (h.control_port != 0) {
    net::Tcp::endpoint control;
    if (net::resolve_endpoint(h.control_host, deploy::kHostBytes, h.control_port, control, why,
                              sizeof why) != Status::kOk) {
      std::snprintf(msg.text, sizeof msg.text, "control host: %s", why);
      return refuse(msg);
    }
    config.host = control;
  }
  const auto me = deploy::name_view(d.peer(d.self()).id, deploy::kNameBytes);
  std::fprintf(stderr,
               "couplet-agent %s: %.*s (agent %u of %u), start state %u, plan of %u states\n",
               kVersion, static_cast<int>(me.size()), me.data(), d.self(), d.agent_count(),
               info.start, storage().core.plan().size());

  g_io.emplace(1);
  g_runtime.set_boot_timeout_ms(opt.boot_timeout_ms);
  const auto tick_ms = static_cast<std::uint32_t>(h.tick * 1000.0f + 0.5f);
  if (g_runtime.start(*g_io, g_node, config, storage().core, storage().core.model(), tick_ms,
                      opt.restart) != Status::kOk) {
    std::fprintf(stderr, "couplet-agent: %s\n",
                 g_node.last_error()[0] ? g_node.last_error() : "cannot start the network");
    return net::kExitNetwork;
  }
  g_io->run();
  return g_runtime.exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  if (allocation_counter_installed()) set_allocation_probe(&counted_allocations);
  bool info = false;
  Options opt;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--restart") == 0) {
      opt.restart = true;
      continue;
    }
    if (std::strcmp(argv[i], "--at") == 0 || std::strcmp(argv[i], "--dead") == 0) {
      const bool at = argv[i][2] == 'a';
      if (i + 1 >= argc) {
        std::fprintf(stderr, "couplet-agent: %s needs a value (see couplet-agent --help)\n",
                     argv[i]);
        return 2;
      }
      const char* v = argv[++i];
      if (at) {
        const auto r = number(v, kMaxWorkspaceRegions);
        if (!r) {
          std::fprintf(stderr, "couplet-agent: --at expects a region index, got '%s'\n", v);
          return 2;
        }
        opt.at = static_cast<RegionId>(*r);
      } else if (!parse_dead(v, opt.dead)) {
        std::fprintf(stderr,
                     "couplet-agent: --dead expects comma-separated agent indices below %zu, got "
                     "'%s'\n",
                     kMaxAgents, v);
        return 2;
      }
      continue;
    }
    if (std::strcmp(argv[i], "--boot-timeout") == 0) {
      const auto r = i + 1 < argc ? number(argv[i + 1], 86401) : std::nullopt;
      if (!r || *r == 0) {
        std::fprintf(stderr,
                     "couplet-agent: --boot-timeout expects whole seconds from 1 to 86400\n");
        return 2;
      }
      opt.boot_timeout_ms = static_cast<std::int64_t>(*r) * 1000;
      ++i;
      continue;
    }
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("couplet-agent %s\n", kVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      print_usage();
      return 0;
    }
    if (std::strcmp(argv[i], "--info") == 0) {
      info = true;
      continue;
    }
    std::fprintf(stderr, "couplet-agent: unknown option '%s' (see couplet-agent --help)\n",
                 argv[i]);
    return 2;
  }
  if (info) return print_info();
  if (opt.restart && !opt.at) {
    std::fprintf(stderr, "couplet-agent: --restart needs --at REGION (see couplet-agent --help)\n");
    return 2;
  }
  return run_agent(opt);
}
