#include "firmware/boot/boot.h"

#include <sodium.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "shared/wire/handshake.h"

namespace couplet::firmware {
namespace {

constinit model::ModelStore<> g_model;
constinit planner::PlannerStorage<kMaxProductStates> g_planner;
AgentCore g_core;
constinit std::uint8_t g_agent_group[kMaxAgents] = {};
constinit std::uint64_t g_prop_providers[kMaxPropositions] = {};
constinit model::UnionStore<> g_union;
constinit InheritedModelStore g_inherited;
constinit GroupInfo g_groups[kMaxGroups] = {};

void say(BootMessage& msg, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(msg.text, sizeof msg.text, fmt, args);
  va_end(args);
}

// A name field as a printable C string (fields are NUL-padded, at most kNameBytes).
struct Name {
  char text[deploy::kNameBytes + 1] = {};
  explicit Name(const char* field) {
    const std::string_view v = deploy::name_view(field, deploy::kNameBytes);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const char c = v[i];
      text[i] = (c >= 0x20 && c < 0x7f) ? c : '?';
    }
  }
};

}  // namespace

AgentStorage storage() {
  return {g_model,
          g_planner,
          g_core,
          std::span<std::uint8_t, kMaxAgents>(g_agent_group),
          std::span<std::uint64_t, kMaxPropositions>(g_prop_providers),
          g_union,
          g_inherited,
          std::span<GroupInfo, kMaxGroups>(g_groups)};
}

namespace {

// Every image, the inheritable tasks' too: a damaged one must not wait for a failure to show.
Status check_images(const deploy::DeploymentView& d, BootMessage& msg) {
  for (std::size_t i = 0; i < d.image_count(); ++i) {
    const Result<image::ImageView> img = image::ImageView::from_bytes(d.image(i));
    if (img.ok()) continue;
    const char* owner = nullptr;
    for (std::size_t g = 0; g < d.group_count() && owner == nullptr; ++g)
      if (d.group(g).image_index == i) owner = d.group(g).name;
    if (owner != nullptr) {
      say(msg, "embedded model image for group '%s' is invalid: %s", Name(owner).text,
          to_string(img.status()));
    } else {
      say(msg, "embedded model image %zu is invalid: %s", i, to_string(img.status()));
    }
    return img.status();
  }
  return Status::kOk;
}

// The sizes of the agent's own image, for --info and the boot log.
void describe(const image::ImageView& img, BootInfo& out) {
  out.image_bytes = img.size_bytes();
  out.product_states = img.product_state_count();
  out.product_edges = img.product_edge_count();
  out.regions = img.region_count();
  out.buchi_states = img.buchi_state_count();
  out.requirements = img.requirement_count();
}

// The team as the record describes it: groups, propositions' providers and the run parameters.
void fill_team(const deploy::DeploymentView& d, const AgentStorage& s, TeamView& team) {
  for (std::size_t a = 0; a < d.agent_count(); ++a) s.agent_group[a] = d.peer(a).group;
  for (std::size_t p = 0; p < d.prop_count(); ++p) s.prop_providers[p] = d.prop(p).provider_groups;
  const deploy::Header& h = d.header();
  team.self = d.self();
  team.agent_count = d.agent_count();
  team.agent_group = s.agent_group.first(d.agent_count());
  team.prop_providers = s.prop_providers.first(d.prop_count());
  team.tick = h.tick;
  team.horizon = h.horizon;
  team.ultimate_time = h.ultimate_time;
  team.alpha = h.suffix_weight;
  team.beta = h.help_weight;
}

// Groups: the virtual order O, capacities and the carried images. An inheritable task's model
// must fit the inheritance store, or the failure would only show when it happens.
Status load_groups(const deploy::DeploymentView& d, std::size_t my_group, const AgentStorage& s,
                   BootMessage& msg) {
  if (d.group_count() > kMaxGroups) {
    say(msg, "embedded deployment record is invalid: %zu groups (at most %zu)", d.group_count(),
        kMaxGroups);
    return Status::kCapacityExceeded;
  }
  for (std::size_t g = 0; g < d.group_count(); ++g) {
    const deploy::GroupEntry& ge = d.group(g);
    GroupInfo& gi = s.groups[g];
    gi.importance = ge.importance;
    gi.inherits = ge.inherits;
    gi.image = {};
    if (ge.image_index == deploy::kNoImage || ge.image_index >= d.image_count()) continue;
    gi.image = d.image(ge.image_index);
    if (g == my_group) continue;
    const Result<image::ImageView> other = image::ImageView::from_bytes(gi.image);
    if (other.ok() && (other->product_state_count() > model::kMaxUnionStates ||
                       other->product_edge_count() > model::kMaxUnionEdges ||
                       other->region_count() > kMaxRegions)) {
      say(msg,
          "model image for group '%s' (a task this agent may inherit) does not fit the "
          "inheritance store: %u states, %u edges (at most %zu, %zu)",
          Name(ge.name).text, other->product_state_count(), other->product_edge_count(),
          model::kMaxUnionStates, model::kMaxUnionEdges);
      return Status::kCapacityExceeded;
    }
  }
  return Status::kOk;
}

// Names the count over capacity when that is why the record was refused (the header was read
// and its size checked before the counts, so reading it again here is safe).
void refuse_record(std::span<const std::uint8_t> record, Status st, BootMessage& msg) {
  if (st == Status::kCapacityExceeded && record.size() >= sizeof(deploy::Header)) {
    deploy::Header h;
    std::memcpy(&h, record.data(), sizeof h);
    if (const auto over = deploy::first_count_over_capacity(h)) {
      say(msg, "embedded deployment record is invalid: %s %zu exceeds its capacity %zu",
          over->field, over->value, over->capacity);
      return;
    }
  }
  say(msg, "embedded deployment record is invalid: %s", to_string(st));
}

// The record's secret key must be the one whose public key the peer table gives this agent:
// otherwise every handshake would fail later, one by one, for a reason nobody sees.
Status check_own_key(const deploy::DeploymentView& d, BootMessage& msg) {
  wire::SecretKey secret;
  std::memcpy(secret.bytes.data(), d.secret_key().data(), secret.bytes.size());
  const Result<wire::PublicKey> derived = wire::public_key_of(secret);
  sodium_memzero(secret.bytes.data(), secret.bytes.size());
  if (derived.ok() &&
      std::memcmp(derived->bytes.data(), d.public_key(d.self()).data(), deploy::kKeyBytes) == 0)
    return Status::kOk;
  say(msg, "embedded secret key does not match this agent's public key in the peer table");
  return Status::kUnauthenticated;
}

}  // namespace

Status boot_agent(std::span<const std::uint8_t> record, bool plan, BootInfo& out, BootMessage& msg,
                  const RestartInfo* restart) {
  bool any = false;
  for (std::size_t i = 0; i < 16 && i < record.size() && !any; ++i) any = record[i] != 0;
  if (!any) {
    say(msg, "no deployment embedded (build the agents with couplet deploy)");
    return Status::kNotFound;
  }
  const Result<deploy::DeploymentView> dep = deploy::DeploymentView::from_bytes(record);
  if (!dep.ok()) {
    refuse_record(record, dep.status(), msg);
    return dep.status();
  }
  const deploy::DeploymentView& d = *dep;
  if (const Status st = check_own_key(d, msg); st != Status::kOk) return st;
  const deploy::PeerEntry& me = d.peer(d.self());
  const Name my_id(me.id);
  const Name my_group(d.group(me.group).name);

  if (const Status st = check_images(d, msg); st != Status::kOk) return st;
  const std::uint32_t image_index = d.group(me.group).image_index;
  if (image_index == deploy::kNoImage || image_index >= d.image_count()) {
    say(msg, "no model image for group '%s' in the deployment record", my_group.text);
    return Status::kNotFound;
  }
  const Result<image::ImageView> own = image::ImageView::from_bytes(d.image(image_index));
  if (!own.ok()) return own.status();  // validated above
  const image::ImageView& img = *own;
  if (img.group_index() != me.group) {
    say(msg, "embedded model image for group '%s' belongs to group %u", my_group.text,
        img.group_index());
    return Status::kCorrupt;
  }
  bool found = false;
  for (std::uint32_t i = 0; i < img.start_count() && !found; ++i)
    if (img.start_agent_index(i) == d.self()) {
      out.start = img.start_state(i);
      found = true;
    }
  if (!found) {
    say(msg, "no start state for agent '%s' in the model image of group '%s'", my_id.text,
        my_group.text);
    return Status::kNotFound;
  }

  out.self = d.self();
  out.group = me.group;
  out.image_index = image_index;
  out.images = static_cast<std::uint32_t>(d.image_count());
  describe(img, out);

  const AgentStorage s = storage();
  TeamView& team = out.team;
  fill_team(d, s, team);
  if (const Status st = load_groups(d, me.group, s, msg); st != Status::kOk) return st;
  team.groups = s.groups.first(d.group_count());
  if (!plan) return Status::kOk;

  if (const Status st = s.model.load(img, me.group); st != Status::kOk) {
    say(msg, "model image for group '%s' does not fit this firmware: %s", my_group.text,
        to_string(st));
    return st;
  }
  out.model = s.model.view();
  const FailoverStorage failover{&s.union_store, &s.inherited};
  if (restart != nullptr) {
    if (const Status st =
            s.core.boot_restart(team, out.model, *restart, s.planner.workspace(), failover);
        st != Status::kOk) {
      say(msg, "cannot resume the task of group '%s' for agent '%s' at region %u: %s",
          my_group.text, my_id.text, restart->region, to_string(st));
      return st;
    }
    return Status::kOk;
  }
  if (const Status st = s.core.boot(team, out.model, out.start, s.planner.workspace(), failover);
      st != Status::kOk) {
    say(msg, "cannot plan the task of group '%s' from the start of agent '%s': %s", my_group.text,
        my_id.text, to_string(st));
    return st;
  }
  return Status::kOk;
}

}  // namespace couplet::firmware
