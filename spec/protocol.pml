/* The collaboration protocol of firmware/core (agent.cpp, failover.cpp) as a Promela model.
 *
 * Agents: two requesters R0, R1 (group 0) that each cross one door whose couple-edge needs
 * both propositions p and q; two candidates for p (agents 2, 3: group 1) and two for q
 * (agents 4, 5: group 2). Every ordered pair of agents has its own FIFO link (a TCP connection,
 * or the lockstep inbox sorted by sender); a message stays on its link for any time and the
 * links are read in any order, so messages of different links overtake each other.
 *
 * A failed requester's task is inherited (failover.cpp, Sec. VI): the helpers' groups may take
 * over the requesters' group (as belt_t and belt_m take over the collectors' task in the depot),
 * so every agent keeps the inheritance election, the winner walks over a bridge into the failed
 * requester's product and crosses the door on its behalf, asking the other helpers for p and q.
 * The failed requester may come back (a break repaired, a crash restarted) and announce Return;
 * the inheritor then gives the task back once its request is finished (on_return, start_return).
 *
 * What each part mirrors is named at the part. docs/protocol-model.md lists the abstractions.
 * spec/check_constants.sh checks the constants below against the firmware headers.
 */

/* ---- constants of the code (checked by spec/check_constants.sh) ------------------------- */
#define ELECTION_TIMEOUT_TICKS 4   /* kTimeoutTicks, elections.h */
#define FAILOVER_TIMEOUT_TICKS 4   /* FailoverTable::kTimeoutTicks, failover.h */
#define HEARTBEAT_MS 1000          /* kHeartbeatSeconds, team.h */
#define HEARTBEAT_MISSES 3         /* kHeartbeatMisses, team.h */
#define MAX_SERVED 32              /* kMaxServed, team.h */
#define MAX_CONFIRM_HELPERS 64     /* wire::kMaxConfirmHelpers = kMaxPropositions */
/* The scenario defaults (host/scenario/scenario.h): run.tick and run.ultimate_time (T_u). */
#define TICK_MS 500
#define ULTIMATE_MS 60000
/* In lockstep a message sent in tick t is handled in tick t + 1. */
#define DELAY_TICKS 1
/* The inheritance relation of the depot (configs/warehouse.json): group 0 is the collectors
 * (the requesters), groups 1 and 2 the belts (the switches). Bit g of INHERITS_h: group h may
 * take over group g's task; IMPORTANCE_h: the group's rank in the virtual order O. */
#define INHERITS_0 0
#define INHERITS_1 1
#define INHERITS_2 1
#define IMPORTANCE_0 3
#define IMPORTANCE_1 1
#define IMPORTANCE_2 1

/* The timing facts the untimed model relies on (see docs/protocol-model.md, "Time"): a live
 * candidate's Bid arrives (request + bid: 2 delays) before the election timeout; a live
 * agent's Heartbeat arrives before the detector's bound; T_u exceeds both, so a re-send
 * follows the end of the elections it repeats. */
#define HB_PERIOD_TICKS (HEARTBEAT_MS / TICK_MS)
#define TIMING_ASSUMPTIONS_HOLD \
  (2 * DELAY_TICKS < ELECTION_TIMEOUT_TICKS && \
   DELAY_TICKS + HB_PERIOD_TICKS <= HEARTBEAT_MISSES * HB_PERIOD_TICKS && \
   ULTIMATE_MS / TICK_MS > ELECTION_TIMEOUT_TICKS + 2 * DELAY_TICKS && \
   ULTIMATE_MS / TICK_MS > HEARTBEAT_MISSES * HB_PERIOD_TICKS + DELAY_TICKS && \
   DELAY_TICKS < FAILOVER_TIMEOUT_TICKS)
/* The model's inheritance takes these: only the requesters' task is inherited, by the helpers'
 * groups, both of the lowest importance (so all four helpers are candidates). */
#define INHERITANCE_AS_MODELLED \
  (INHERITS_0 == 0 && INHERITS_1 == 1 && INHERITS_2 == 1 && IMPORTANCE_1 == IMPORTANCE_2 && \
   IMPORTANCE_1 < IMPORTANCE_0)

/* ---- the team ------------------------------------------------------------------------ */
#define N 6        /* agents */
#define NR 2       /* requesters: 0, 1 */
#define NS 3       /* request slots: R0's, R1's and the inheritor's (one failure: one inheritor) */
#define HEIR 2     /* the inheritor's slot */
#define NOBODY 6   /* kNoAgent */
#define CHI 3      /* the door's requirement: bit 0 = p, bit 1 = q */
#define LINK_CAP 4 /* messages one link holds (an overflow is an assertion failure) */
#ifndef MAX_FAILURES
#define MAX_FAILURES 1 /* crashes and breaks in one run */
#endif
#ifdef ONLY_FAILS
#define may_fail(a) ((a) == ONLY_FAILS) /* only this agent crashes or breaks */
#else
#define may_fail(a) true
#endif
#ifndef FAIL_KIND
#define FAIL_KIND 0 /* M_BREAK or M_CRASH: failures of that kind only; 0: either */
#endif
#ifndef REQUESTERS
#define REQUESTERS 2 /* how many of R0, R1 ask (1: R1 stays away from the door) */
#endif

#define group(a) ((a) / 2)
#define prop_of(h) (group(h) - 1)                   /* the proposition helper h provides */
#define provides(a, p) ((a) >= 2 && prop_of(a) == (p))
#define E(h, s) ((h) * NS + (s))                    /* election / service of h for slot s */
/* Without conditional expressions: Spin's inline arguments cannot hold them. */
#define slot_of(a) (((a) < NR) * (a) + ((a) >= NR) * HEIR) /* the slot of a request from a */
#define agent_of(s) (((s) < NR) * (s) + ((s) >= NR) * heir) /* the agent asking in slot s */
#define MS slot_of(me)
#define K(x, a) ((x) * N + (a))                     /* what x knows of a */

#define serving_any(h) (served[E(h, 0)] || served[E(h, 1)] || served[E(h, 2)])

mtype = { REQ, BID, REPLY, CONFIRM, WARN, INH, RET };
mtype = { M_BREAK, M_CRASH };

/* Fields: REQ(chi, resend_count), BID(slot, cost), REPLY(slot, prop), CONFIRM(slot),
 * WARN(failed, kind), INH(cost, 0) (the Inherit bid; one failure, so one failure id), RET(agent, 0)
 * (Return: the repaired or restarted requester is back). The sender is the link's source.
 * Request ids are left out: every requester makes one request, and a repaired one asks again
 * only once everything of its first request has settled (may_repair), so no message of the old
 * id is left to be told apart from the new one. */
chan link[N * N] = [LINK_CAP] of { mtype, byte, byte };

/* Costs (Eq. 1 in fixed point): 0 is "already serving" (kBidAlreadyServing beats every
 * ordinary bid, so it orders like the lowest cost), 1 and 2 real detours, 3 a decline. */
#define SERVING 0
#define DECLINE 3

/* ---- requesters: AgentCore::Outstanding and the plan around the door ------------------ */
#define FAR 0  /* before the predecessor of the door */
#define WAIT 1 /* at the predecessor (waits there for the replies) */
#define DOOR 2 /* in the coupled region pi_c */
#define PAST 3 /* left pi_c by the couple-edge */
byte rloc[NS];
bool ractive[NS];   /* outstanding_.active */
byte rreplied[NS];  /* outstanding_.replied */
byte rhelper[NS * 2]; /* outstanding_.helper[p] */
bool rinside[NS];   /* outstanding_.inside */
byte rextra[NS];    /* outstanding_.extra (bit per agent) */
byte rresends[NS];  /* outstanding_.resends (only zero or not matters on the wire) */
bool rdone[NS];

/* ---- helpers: the detour R+ and the service (Served) --------------------------------- */
#define HOME 0 /* on its own plan */
#define GO 1   /* on the detour, before the providing state (detour_via_) */
#define PROV 2 /* at the providing state */
#define BACK 3 /* on the detour after it, walking back to the plan's next accepting state */
byte hloc[N];
bool fresh[N];       /* now - serving_since_ < T_u: may bid "already serving" */
bool atprov[N];      /* at_provider_ */
bool served[N * NS]; /* served_ holds slot s's request */
bool hreplied[N * NS];

/* Elections (AgentCore::Election) of helper h for slot s's request. */
bool ex[N * NS];     /* the entry exists */
bool hreq[N * NS];   /* have_request */
bool dec[N * NS];    /* decided */
bool hw[N * NS];     /* have_winner */
byte winner[N * NS];
byte cand[N * NS];   /* candidates (bit per agent) */
byte bfrom[N * NS];  /* bids_from */
byte bcost[N * NS];  /* best_cost */
byte bbid[N * NS];   /* best_bidder */
bool anyb[N * NS];   /* any_bid */
bool bsent[N * NS];  /* bid_sent */
bool mserv[N * NS];  /* my_serving */

/* ---- failures: PeerInfo and the ground truth ----------------------------------------- */
bool kf[N * N];  /* peers_[a].failed as x knows it */
bool kc[N * N];  /* peers_[a].crashed as x knows it */
bool broken[N];
bool crashed[N];
byte nfail;
/* Ghosts for the properties. */
bool failed_ever[N + 1]; /* crashed or broke at some time (N: nobody, never) */
bool warned[N];      /* a Warning about it was sent */
bool requested[NS];  /* its first Request was sent */
bool answered[NS];   /* it held a Reply for every proposition at some time */
byte inq[N];         /* messages on the links into each agent */

/* ---- inheritance: FailoverElection, PeerInfo::task, Pending and Bridge ---------------- */
/* One failure, so at most one inheritance election per agent (re-opened after T_u when nobody
 * could take the task). */
bool fo[N];    /* the election exists and is not closed */
bool fd[N];    /* decided */
byte fc[N];    /* candidates (bit per agent) */
byte ff[N];    /* bids_from (before the election opens: the bids kept for it) */
byte fcost[N * N]; /* costs[b] as x has it, at K(x, b) */
byte fk[N];    /* best_cost */
byte fb[N];    /* best */
bool fa[N];    /* any_bid */
byte ftask;    /* the orphaned task (its owner: a requester), NOBODY before a failure */
byte kh[N];    /* whom x's book says runs the orphaned task (peers_[*].task), NOBODY: nobody */
bool pinh[N];  /* pending_.inherit: won, starts once free and standing */
byte ist[N];   /* 0: own task; 1: walking to the bridge (Transfer::kInherit); 2: in the task */
byte heir = NOBODY; /* the agent that asks in slot HEIR (the sender of its Requests) */
byte nheirs;   /* ghost: agents that won and have not given the task back */
bool gb[N];    /* pending_.give_back: the owner is back; return once the request is finished */
bool rep[NR];  /* ghost: the requester was repaired (or restarted) and announced Return */
bool gave[N];  /* ghost: this agent ran the orphaned task and gave it back */
byte hwin = NOBODY; /* ghost: the winner the first book named */

/* ---- sending: AgentCore::send (nothing goes to an agent known to have crashed) -------- */
inline send(to, k, x, y) {
  if
  :: !kc[K(me, to)] ->
     assert(nfull(link[(me) * N + (to)]));
     link[(me) * N + (to)]!k, x, y;
     inq[to]++;
     printf("@ %d -> %d: %e %d %d\n", me, to, k, x, y)
  :: else -> skip
  fi
}

/* ---- inheritance: open_failover / failover_bid / bid_failover / on_inherit ------------ */
/* AgentCore::failover_bid: a decline unless free_for_failover (not broken, serving nobody, on
 * its own plan and not on or joining a detour, no inheritance pending); else the union plan's
 * cost (1, or 1 and 2 with TWO_COSTS: the model does not build the union model). */
inline failover_bid() {
  if
  :: me < NR || broken[me] || serving_any(me) || hloc[me] != HOME || pinh[me] || ist[me] != 0 ->
     cost = DECLINE
  :: else ->
#ifdef TWO_COSTS
     if :: cost = 1 :: cost = 2 fi
#else
     cost = 1
#endif
  fi
}

/* AgentCore::on_inherit and FailoverElection::record (once per candidate). A bid that comes
 * before the Warning (its link was faster) is kept until the election opens (keep_early); one
 * for an election closed by the Return is ignored (known). */
inline on_inherit(bidder, c) {
  if
  :: ((!fo[me] && !fd[me]) || (fo[me] && !fd[me] && ((fc[me] >> bidder) & 1))) &&
     !((ff[me] >> bidder) & 1) ->
     ff[me] = ff[me] | (1 << bidder);
     fcost[K(me, bidder)] = c
  :: else -> skip
  fi
}

/* FailoverElection::pick: the minimum among the candidates that bid, ties to the lower id. */
inline pick() {
  fa[me] = false;
  i = NR;
  do
  :: i < N ->
     if
     :: ((fc[me] & ff[me]) >> i) & 1 && (!fa[me] || fcost[K(me, i)] < fk[me]) ->
        fa[me] = true; fk[me] = fcost[K(me, i)]; fb[me] = i
     :: else -> skip
     fi;
     i++
  :: else -> break
  od
}

/* AgentCore::bid_failover: the Inherit bid to everybody (broadcast), and to itself. */
inline bid_failover() {
  failover_bid();
  i = 0;
  do
  :: i < N -> if :: i != me -> send(i, INH, cost, 0) :: else -> skip fi; i++
  :: else -> break
  od;
  on_inherit(me, cost)
}

/* AgentCore::open_failover for the failed requester a's task: the candidates are the live
 * agents on their own task (live_own, by this agent's book) of the groups that may inherit
 * group 0, of the lowest importance: helpers 2..5. None: decided without a winner (elected
 * again after T_u). */
inline open_failover(a) {
  assert(INHERITANCE_AS_MODELLED);
  fo[me] = true; fd[me] = false; fk[me] = 0; fb[me] = 0; fa[me] = false;
  fc[me] = 0;
  i = NR;
  do
  :: i < N ->
     if :: i != a && !kf[K(me, i)] && kh[me] != i -> fc[me] = fc[me] | (1 << i)
     :: else -> skip fi;
     i++
  :: else -> break
  od;
  ff[me] = ff[me] & fc[me]; /* the bids kept from before: the candidates' only */
  if
  :: fc[me] == 0 -> fd[me] = true
  :: (fc[me] >> me) & 1 -> bid_failover()
  :: else -> skip
  fi
}

/* AgentCore::decide_failovers: complete, or past FailoverTable::kTimeoutTicks, which comes after
 * every candidate's Inherit bid has arrived (TIMING_ASSUMPTIONS_HOLD): taken once no missing
 * candidate's bid is on its way here and no Warning is on its way to that candidate. The winner
 * runs the task from now on in this agent's book (liveness_.peer(best).task). */
#define warn_into(c) \
  (link[0 * N + (c)]??[WARN, _, _] || link[1 * N + (c)]??[WARN, _, _] || \
   link[2 * N + (c)]??[WARN, _, _] || link[3 * N + (c)]??[WARN, _, _] || \
   link[4 * N + (c)]??[WARN, _, _] || link[5 * N + (c)]??[WARN, _, _])
#define fsilent(me, c) \
  ((((fc[me] & ~ff[me]) >> (c)) & 1) == 0 || (!link[(c) * N + (me)]??[INH, _, _] && !warn_into(c)))
#define may_decide_failover(me) \
  (fo[me] && !fd[me] && \
   ((ff[me] & fc[me]) == fc[me] || (fsilent(me, 2) && fsilent(me, 3) && fsilent(me, 4) && fsilent(me, 5))))

inline decide_failover() {
  pick();
  printf("@ %d decides the inheritance: winner %d cost %d\n", me, fb[me], fk[me]);
  fd[me] = true;
  if
  :: fa[me] && fk[me] != DECLINE ->
     /* Every agent's book names the same winner. */
     assert(hwin == NOBODY || hwin == fb[me]);
     hwin = fb[me];
     kh[me] = fb[me];
     if :: fb[me] == me -> pinh[me] = true; nheirs++ :: else -> skip fi
  :: else -> skip
  fi
}

/* ---- AgentCore::warn and AgentCore::on_warning ---------------------------------------- */
inline on_warning(a, kind) {
  if
  :: kf[K(me, a)] -> skip /* idempotent: one failure, however many reports */
  :: else ->
     kf[K(me, a)] = true;
     kc[K(me, a)] = (kind == M_CRASH);
     if
     :: me < NR && ractive[me] && !rinside[me] ->
        /* forget_failed, the own request: a proposition the failed agent held is asked for
         * again. (The inheritor asks after the one failure of the run, so only R0 and R1.) */
        j = 0;
        do
        :: j < 2 ->
           if
           :: (rreplied[me] >> j) & 1 && rhelper[me * 2 + j] == a ->
              rreplied[me] = rreplied[me] & ~(1 << j)
           :: else -> skip
           fi;
           j++
        :: else -> break
        od;
        if
        :: a >= 2 && ((CHI & ~rreplied[me]) >> prop_of(a)) & 1 -> send_request(true)
        :: else -> skip
        fi
     :: me >= NR ->
        /* forget_failed: a helper serving the failed requester unlocks. */
        if
        :: a < NR && served[E(me, a)] ->
           served[E(me, a)] = false;
           hreplied[E(me, a)] = false;
           if
           :: !serving_any(me) -> atprov[me] = false
           :: else -> skip
           fi
        :: else -> skip
        fi;
        /* Elections: the failed requester's are void; a failed candidate is not waited for;
         * a failed winner's election is open again for the re-send. */
        j = 0;
        do
        :: j < NS ->
           if
           :: j == a -> clear_election(j)
           :: else ->
              cand[E(me, j)] = cand[E(me, j)] & ~(1 << a);
              if
              :: dec[E(me, j)] && hw[E(me, j)] && winner[E(me, j)] == a -> hw[E(me, j)] = false
              :: else -> skip
              fi;
              if
              :: ex[E(me, j)] && !dec[E(me, j)] && anyb[E(me, j)] && bbid[E(me, j)] == a ->
                 bfrom[E(me, j)] = 0;
                 anyb[E(me, j)] = false;
                 if
                 :: bsent[E(me, j)] && (cand[E(me, j)] >> me) & 1 -> send_bid(j)
                 :: else -> skip
                 fi
              :: else -> skip
              fi
           fi;
           j++
        :: else -> break
        od
     :: else -> skip
     fi;
     /* open_failover: a requester's task goes to an inheritance election. */
     if :: a < NR -> ftask = a; open_failover(a) :: else -> skip fi
  fi
}

inline warn(a, kind) {
  warned[a] = true;
  i = 0;
  do
  :: i < N -> if :: i != me -> send(i, WARN, a, kind) :: else -> skip fi; i++
  :: else -> break
  od;
  on_warning(a, kind)
}

/* ---- requester side: look_ahead / send_request / on_reply / arrive -------------------- */
/* AgentCore::send_request: to every other agent it believes live on its own task (is_candidate)
 * that provides a proposition of chi (all of it the first time, the missing ones on a
 * re-send). */
inline send_request(resend) {
  chi = (resend -> (CHI & ~rreplied[MS]) : CHI);
  if
  :: resend -> rresends[MS] = 1
  :: else -> requested[MS] = true
  fi;
  i = NR;
  do
  :: i < N ->
     if
     :: ((chi >> prop_of(i)) & 1) && !kf[K(me, i)] && i != me && kh[me] != i ->
        send(i, REQ, chi, rresends[MS])
     :: else -> skip
     fi;
     i++
  :: else -> break
  od
}

/* AgentCore::on_reply */
inline on_reply(h, p) {
  if
  :: kf[K(me, h)] -> skip
  :: else ->
     if
     :: !ractive[MS] || ((rreplied[MS] >> p) & 1 && rhelper[MS * 2 + p] != h) ->
        /* A helper that arrived for a request already served by another one (or finished):
         * release it now, or with the crossing when one is under way. */
        if
        :: ractive[MS] && rinside[MS] -> rextra[MS] = rextra[MS] | (1 << h)
        :: else -> send(h, CONFIRM, MS, 0)
        fi
     :: else ->
        if
        :: (rreplied[MS] >> p) & 1 -> skip /* the same helper again */
        :: else ->
           rreplied[MS] = rreplied[MS] | (1 << p);
           rhelper[MS * 2 + p] = h;
           if :: rreplied[MS] == CHI -> answered[MS] = true :: else -> skip fi
        fi
     fi
  fi
}

/* AgentCore::arrive, leaving the coupled region: Confirm to every helper (and to the late
 * ones in extra). */
inline confirm_crossing() {
  i = NR;
  do
  :: i < N ->
     if
     :: rhelper[MS * 2 + prop_of(i)] == i || (rextra[MS] >> i) & 1 -> send(i, CONFIRM, MS, 0)
     :: else -> skip
     fi;
     i++
  :: else -> break
  od;
  ractive[MS] = false;
  rdone[MS] = true
}

/* ---- helper side: on_request / send_bid / my_bid / on_bid / decide_elections / win ----- */
inline clear_election(r) {
  ex[E(me, r)] = false; hreq[E(me, r)] = false; dec[E(me, r)] = false; hw[E(me, r)] = false;
  winner[E(me, r)] = 0; cand[E(me, r)] = 0; bfrom[E(me, r)] = 0; bcost[E(me, r)] = 0;
  bbid[E(me, r)] = 0; anyb[E(me, r)] = false; bsent[E(me, r)] = false; mserv[E(me, r)] = false
}

/* AgentCore::on_bid (also for the own bid) */
inline on_bid(r, bidder, cost) {
  ex[E(me, r)] = true;
  if
  :: dec[E(me, r)] || (bfrom[E(me, r)] >> bidder) & 1 -> skip
  :: else ->
     bfrom[E(me, r)] = bfrom[E(me, r)] | (1 << bidder);
     if
     :: !anyb[E(me, r)] || cost < bcost[E(me, r)] ||
        (cost == bcost[E(me, r)] && bidder < bbid[E(me, r)]) ->
        anyb[E(me, r)] = true;
        bcost[E(me, r)] = cost;
        bbid[E(me, r)] = bidder
     :: else -> skip
     fi
  fi
}

/* AgentCore::my_bid: the Eq. 1 cost (1 or 2: the model does not compute detours), a
 * decline, or "already serving" (Sec. V-B, with the turns after T_u). */
inline my_bid(r) {
  if
  :: broken[me] || pinh[me] || ist[me] != 0 -> cost = DECLINE
  :: else ->
     if
     :: serving_any(me) ->
        cost = ((fresh[me] || served[E(me, r)]) -> SERVING : DECLINE)
     :: else ->
        if
        :: hloc[me] == PROV && fresh[me] -> cost = SERVING /* just unlocked, still there */
        :: hloc[me] == HOME ->
#ifdef TWO_COSTS
           if :: cost = 1 :: cost = 2 fi
#else
           cost = 1 /* equal detours: the lower id wins */
#endif
        :: else -> cost = DECLINE /* walking back from the last help */
        fi
     fi
  fi
}

/* AgentCore::send_bid */
inline send_bid(r) {
  my_bid(r);
  bsent[E(me, r)] = true;
  mserv[E(me, r)] = (cost == SERVING);
  i = NR;
  do
  :: i < N -> if :: i != me && (cand[E(me, r)] >> i) & 1 -> send(i, BID, r, cost)
              :: else -> skip fi; i++
  :: else -> break
  od;
  on_bid(r, me, cost)
}

/* AgentCore::on_request */
inline on_request(r, rchi, rc) {
  if
  :: broken[me] || ist[me] != 0 || ((rchi >> prop_of(me)) & 1) == 0 -> skip
  :: else ->
     if
     :: ex[E(me, r)] && dec[E(me, r)] && !(hw[E(me, r)] && rc == 0) ->
        clear_election(r) /* a re-send: elect again */
     :: else -> skip
     fi;
     if
     :: ex[E(me, r)] && dec[E(me, r)] -> skip /* a duplicate of the first send */
     :: bsent[E(me, r)] -> skip /* a duplicate while the election runs */
     :: else ->
        ex[E(me, r)] = true;
        hreq[E(me, r)] = true;
        i = NR;
        do
        :: i < N ->
           if :: provides(i, prop_of(me)) && !kf[K(me, i)] && kh[me] != i && i != agent_of(r) ->
                 cand[E(me, r)] = cand[E(me, r)] | (1 << i)
           :: else -> skip fi;
           i++
        :: else -> break
        od;
        send_bid(r)
     fi
  fi
}

/* AgentCore::arrive_at_provider */
inline arrive_at_provider() {
  atprov[me] = true;
  i = 0;
  do
  :: i < NS ->
     if
     :: served[E(me, i)] && !hreplied[E(me, i)] ->
        send(agent_of(i), REPLY, i, prop_of(me)); hreplied[E(me, i)] = true
     :: else -> skip
     fi;
     i++
  :: else -> break
  od
}

/* AgentCore::win */
inline win(r) {
  if
  :: broken[me] || pinh[me] || ist[me] != 0 -> skip
  :: else ->
     if
     :: !serving_any(me) && hloc[me] == PROV ->
        /* Still at the providing state of the last detour: lock again here. */
        served[E(me, r)] = true;
        arrive_at_provider()
     :: served[E(me, r)] ->
        /* Re-elected for a request it serves (a re-send): say so again if it is there. */
        if :: atprov[me] -> send(agent_of(r), REPLY, r, prop_of(me)) :: else -> skip fi
     :: !served[E(me, r)] && serving_any(me) ->
        served[E(me, r)] = true;
        if
        :: atprov[me] -> send(agent_of(r), REPLY, r, prop_of(me)); hreplied[E(me, r)] = true
        :: else -> skip
        fi
     :: !serving_any(me) && hloc[me] != PROV ->
        /* A new detour R+ (from the plan, or from the way back), served from now. */
        served[E(me, r)] = true;
        fresh[me] = true;
        if
        :: hloc[me] == HOME -> /* detour_via_ == 0: it stands at a providing state */
           hloc[me] = PROV; printf("@ %d at PROV\n", me); arrive_at_provider()
        :: true -> hloc[me] = GO; printf("@ %d at GO\n", me)
        fi
     fi
  fi
}

/* AgentCore::decide_elections, for r's election: complete, or past the timeout. The timeout
 * comes after every message in flight has arrived (TIMING_ASSUMPTIONS_HOLD): it is taken once
 * no missing candidate's Bid for r is on its way to this agent and no Request of r's is on its
 * way to that candidate (a Warning still on its way may be overtaken). */
#define complete(me, r) ((bfrom[E(me, r)] & cand[E(me, r)]) == cand[E(me, r)])
#define silent_ok(me, r, c) \
  ((((cand[E(me, r)] & ~bfrom[E(me, r)]) >> (c)) & 1) == 0 || \
   (!link[(c) * N + (me)]??[BID, eval(r), _] && !link[agent_of(r) * N + (c)]??[REQ, _, _]))
#define may_decide(me, r) \
  (ex[E(me, r)] && !dec[E(me, r)] && hreq[E(me, r)] && \
   (complete(me, r) || (silent_ok(me, r, 2) && silent_ok(me, r, 3) && \
                        silent_ok(me, r, 4) && silent_ok(me, r, 5))))

inline decide(r) {
  printf("@ %d decides for %d: winner %d cost %d\n", me, r, bbid[E(me, r)], bcost[E(me, r)]);
  dec[E(me, r)] = true;
  hw[E(me, r)] = anyb[E(me, r)] && bcost[E(me, r)] != DECLINE;
  winner[E(me, r)] = bbid[E(me, r)];
  if :: hw[E(me, r)] && winner[E(me, r)] == me -> win(r) :: else -> skip fi
}

/* AgentCore::on_confirm */
inline on_confirm(r) {
  if
  :: served[E(me, r)] ->
     served[E(me, r)] = false;
     hreplied[E(me, r)] = false;
     if :: !serving_any(me) -> atprov[me] = false :: else -> skip fi
  :: else -> skip
  fi
}

/* AgentCore::on_return: a is back, its failure forgotten in this agent's book; its elections
 * are over (elections_.drop_requester); whoever ran its task runs its own again in every book.
 * The inheritor itself turns around if it is still walking to the bridge with no request
 * outstanding (resume_when_standing), else gives the task back once it is free
 * (pending_.give_back, start_pending); a won inheritance not yet started is dropped; the
 * inheritance election is closed. */
inline on_return(a) {
  kf[K(me, a)] = false;
  kc[K(me, a)] = false;
  if :: me >= NR -> clear_election(a) :: else -> skip fi;
  if
  :: kh[me] != NOBODY && ftask == a ->
     if
     :: kh[me] == me && ist[me] == 1 && !ractive[HEIR] ->
        ist[me] = 0; nheirs--; gave[me] = true; printf("@ %d turns around\n", me)
     :: kh[me] == me && ist[me] != 0 && !(ist[me] == 1 && !ractive[HEIR]) -> gb[me] = true
     :: else -> skip
     fi;
     kh[me] = NOBODY
  :: else -> skip
  fi;
  if :: pinh[me] && ftask == a -> pinh[me] = false; nheirs-- :: else -> skip fi;
  if :: ftask == a -> fo[me] = false; fd[me] = true :: else -> skip fi
}

/* AgentCore::repair_here (a break) and AgentCore::restart (a crash, `--restart`): Return to
 * everybody (broadcast), on_return for itself, and the own task resumed (resume_own_task): a
 * requester that has not crossed asks again for the door (requester_.reset, then look_ahead). */
inline return_here() {
  rep[me] = true;
  printf("@ %d is back\n", me);
  i = 0;
  do
  :: i < N -> if :: i != me -> send(i, RET, me, 0) :: else -> skip fi; i++
  :: else -> break
  od;
  on_return(me);
  if
  :: !rdone[me] ->
     ractive[me] = false; requested[me] = false; rreplied[me] = 0; rinside[me] = false;
     rextra[me] = 0; rresends[me] = 0; rloc[me] = FAR
  :: else -> skip
  fi
}

/* AgentCore::handle: one message from link src -> me. */
inline handle(src) {
  if
  :: k == WARN -> on_warning(x, y)
  :: k == REQ -> on_request(slot_of(src), x, y)
  :: k == INH -> on_inherit(src, x)
  :: k == BID -> on_bid(x, src, y)
  :: k == REPLY -> on_reply(src, y)
  :: k == CONFIRM -> on_confirm(x)
  :: k == RET -> on_return(x)
  fi
}

/* AgentCore::apply_control, a break: whatever it was doing is abandoned; it warns for
 * itself and stays (still listening). A crash ends the process. */
inline fail_here() {
  nfail++;
  failed_ever[me] = true;
  if
  :: FAIL_KIND != M_CRASH -> broken[me] = true; printf("@ %d breaks\n", me);
     if
     :: me < NR -> ractive[me] = false
     :: else -> served[E(me, 0)] = false; served[E(me, 1)] = false; served[E(me, 2)] = false;
                atprov[me] = false
     fi;
     warn(me, M_BREAK)
  :: FAIL_KIND != M_BREAK -> crashed[me] = true; printf("@ %d crashes\n", me)
  fi
}

/* AgentCore::check_liveness, abstracted: a crash of a group member is seen after the
 * heartbeat bound; the lowest-id live member of the group (as this agent knows it) warns. */
#define other(me) ((me) ^ 1)
#define lost_member(me) (crashed[other(me)] && !kf[K(me, other(me))])

/* Nothing is in flight towards a live agent and no election of r's is open: T_u after the
 * last send every message has arrived and every election ended (TIMING_ASSUMPTIONS_HOLD). */
#define idle_links \
  ((crashed[0] || inq[0] == 0) && (crashed[1] || inq[1] == 0) && (crashed[2] || inq[2] == 0) && \
   (crashed[3] || inq[3] == 0) && (crashed[4] || inq[4] == 0) && (crashed[5] || inq[5] == 0))
#define open_el(h, r) (ex[E(h, r)] && hreq[E(h, r)] && !dec[E(h, r)] && !crashed[h])
#define no_open(r) (!open_el(2, r) && !open_el(3, r) && !open_el(4, r) && !open_el(5, r))

/* AgentCore::handle of one message, from any link into this agent that holds one. */
#define RECV \
  :: atomic { if :: nempty(link[0 * N + me]) -> x = 0 :: nempty(link[1 * N + me]) -> x = 1 \
                 :: nempty(link[2 * N + me]) -> x = 2 :: nempty(link[3 * N + me]) -> x = 3 \
                 :: nempty(link[4 * N + me]) -> x = 4 :: nempty(link[5 * N + me]) -> x = 5 fi; \
              src = x; link[src * N + me]?k, x, y; inq[me]--; \
              printf("@ %d <- %d: %e %d %d\n", me, src, k, x, y); handle(src); src = 0; CLR }

/* The scratch variables are cleared after every step, so equal agent states are equal. */
#define CLR k = 0; x = 0; y = 0; i = 0; j = 0; chi = 0; cost = 0

#define acting(me) ((me) < REQUESTERS || ist[me] == 2) /* runs a task with the door */
/* A failed requester may be repaired (a break) or restarted (a crash) once its task has an
 * inheritor in some book, outside the door (a restart there is a start violation, and a repair
 * there is not covered), and once everything of its first request has settled: no message of it
 * or about it on a link, no election of it open, every live agent knows the failure. A repair
 * comes T_u or more after the failure in the model's scenarios (TIMING_ASSUMPTIONS_HOLD: then
 * every such message has arrived and every such election ended). */
#define out_empty(a) \
  (len(link[(a) * N + 0]) + len(link[(a) * N + 1]) + len(link[(a) * N + 2]) + \
   len(link[(a) * N + 3]) + len(link[(a) * N + 4]) + len(link[(a) * N + 5]) == 0)
#define nobid(f, t, a) (!link[(f) * N + (t)]??[BID, eval(a), _])
#define no_bids_for(a) \
  (nobid(2, 3, a) && nobid(2, 4, a) && nobid(2, 5, a) && nobid(3, 2, a) && nobid(3, 4, a) && \
   nobid(3, 5, a) && nobid(4, 2, a) && nobid(4, 3, a) && nobid(4, 5, a) && nobid(5, 2, a) && \
   nobid(5, 3, a) && nobid(5, 4, a))
#define knows(x, a) (crashed[x] || kf[K(x, a)])
#define known_by_all(a) \
  (knows(0, a) && knows(1, a) && knows(2, a) && knows(3, a) && knows(4, a) && knows(5, a))
#define may_repair(me) \
  ((me) < NR && hwin != NOBODY && !rep[me] && rloc[me] != DOOR && out_empty(me) && \
   (crashed[me] || inq[me] == 0) && no_bids_for(me) && no_open(me) && known_by_all(me))
#define no_serving_bid(me, s) (!(ex[E(me, s)] && !dec[E(me, s)] && bsent[E(me, s)] && mserv[E(me, s)]))
/* Every agent still running has decided the inheritance (in lockstep all do so in one tick,
 * before the winner can take a step towards the bridge). */
#define decided_all \
  ((crashed[0] || fd[0]) && (crashed[1] || fd[1]) && (crashed[2] || fd[2]) && \
   (crashed[3] || fd[3]) && (crashed[4] || fd[4]) && (crashed[5] || fd[5]))

/* One agent: AgentCore::step's parts as separate atomic steps, in any order. Its walk (move and
 * arrive) is the process Walker(me), so that weak fairness gives every walk its steps. */
proctype Agent(byte me) {
  mtype k;
  byte x, y, i, j, chi, cost, src;
  assert(TIMING_ASSUMPTIONS_HOLD);
end:
  do
  RECV
  /* check_liveness: the other member of the group has crashed; this one reports it. */
  :: atomic { lost_member(me) -> warn(other(me), M_CRASH); CLR }
  /* A failure of this agent (at most MAX_FAILURES in a run). */
  :: atomic { nfail < MAX_FAILURES && !failed_ever[me] && may_fail(me) -> fail_here();
              if :: crashed[me] -> goto end_dead :: else -> skip fi; CLR }
  /* Requester (R0, R1, or the inheritor in the inherited task). look_ahead: the door comes
   * into the horizon; a re-send after T_u. look_ahead opens no new request while
   * pending_.give_back: an inheritor that learns of the Return on an edge (start_pending waits
   * until it stands) only finishes a request it had open. With OLD_LOOK_AHEAD the guard is left
   * out, as the code had it, and Spin finds the assertion below violated. */
#ifdef OLD_LOOK_AHEAD
  :: atomic { acting(me) && !broken[me] && !requested[MS] ->
#else
  :: atomic { acting(me) && !broken[me] && !requested[MS] && !gb[me] ->
#endif
              assert(!gb[me]);
              ractive[MS] = true;
              rloc[MS] = WAIT; printf("@ %d at WAIT\n", me); send_request(false); CLR }
  :: atomic { acting(me) && !broken[me] && ractive[MS] && rreplied[MS] != CHI && idle_links &&
              no_open(MS) -> send_request(true); CLR }
  /* move / may_depart / arrive (it asks once it reaches the door's predecessor): into the
   * door once every proposition is replied; out of it by the couple-edge, then Confirm. */
  :: atomic { acting(me) && !broken[me] && ractive[MS] && rloc[MS] == WAIT && rreplied[MS] == CHI ->
              rloc[MS] = DOOR; printf("@ %d at DOOR\n", me); rinside[MS] = true; CLR }
  :: atomic { acting(me) && !broken[me] && ractive[MS] && rloc[MS] == DOOR && rreplied[MS] == CHI ->
              rloc[MS] = PAST; printf("@ %d at PAST\n", me); confirm_crossing(); CLR }
  /* Helper. decide_elections. */
  :: atomic { me >= NR && may_decide(me, 0) -> decide(0); CLR }
  :: atomic { me >= NR && may_decide(me, 1) -> decide(1); CLR }
  :: atomic { me >= NR && may_decide(me, HEIR) -> decide(HEIR); CLR }
  /* decide_failovers (every agent keeps the book, a broken one too). */
  :: atomic { may_decide_failover(me) -> decide_failover(); CLR }
  /* start_pending / start_inheritance: won, and free (serving nobody, on its own plan, not on
   * a detour, no "already serving" bid open): it runs the failed requester's task from now on
   * and walks to the bridge. */
  :: atomic { pinh[me] && !broken[me] && !serving_any(me) && hloc[me] == HOME &&
              no_serving_bid(me, 0) && no_serving_bid(me, 1) && no_serving_bid(me, HEIR) ->
              pinh[me] = false; ist[me] = 1; heir = me; printf("@ %d inherits %d\n", me, ftask); CLR }
  /* start_pending, pending_.give_back: the request for the task is finished and it serves
   * nobody: start_return, back to its own task (resume_own_task). */
  :: atomic { gb[me] && !broken[me] && !ractive[HEIR] && !serving_any(me) ->
              gb[me] = false; ist[me] = 0; nheirs--; gave[me] = true;
              printf("@ %d gives the task back\n", me); CLR }
  /* Repair after a break (AgentCore::repair_here). */
  :: atomic { broken[me] && may_repair(me) -> broken[me] = false; return_here(); CLR }
  od;
  /* Restart after a crash (AgentCore::restart): a new process, whose links start empty (the old
   * connections went with the old one) and whose book of inheritance elections is empty. */
end_dead:
  atomic { may_repair(me) ->
           crashed[me] = false;
           i = 0;
           do
           :: i < N -> do :: nempty(link[i * N + me]) -> link[i * N + me]?k, x, y; inq[me]--
                        :: empty(link[i * N + me]) -> break od; i++
           :: else -> break
           od;
           fo[me] = false; fd[me] = false; ff[me] = 0; kh[me] = NOBODY;
           return_here(); CLR };
  goto end
}

/* An agent's walk (AgentCore::move / depart / arrive). Helper: on the detour, at the providing
 * state (arrive_at_provider); away once it serves nobody and no "already serving" bid of its is
 * open; back on its plan. The inheritor: over the bridge into the inherited product
 * (cross_bridge_arrived). A crashed agent's walk stops; a broken one stands. */
proctype Walker(byte me) {
  byte i;
end:
  do
  :: atomic { !broken[me] && !crashed[me] && hloc[me] == GO -> hloc[me] = PROV;
              printf("@ %d at PROV\n", me);
              if :: serving_any(me) && !atprov[me] -> arrive_at_provider() :: else -> skip fi; i = 0 }
  :: atomic { !broken[me] && !crashed[me] && hloc[me] == PROV && !serving_any(me) &&
              no_serving_bid(me, 0) && no_serving_bid(me, 1) && no_serving_bid(me, HEIR) ->
              hloc[me] = BACK; printf("@ %d at BACK\n", me) }
  :: atomic { !broken[me] && !crashed[me] && hloc[me] == BACK -> hloc[me] = HOME; printf("@ %d at HOME\n", me) }
  /* Helpers take turns: T_u of continuous service has passed. */
  :: atomic { !crashed[me] && fresh[me] && hloc[me] != HOME -> fresh[me] = false; printf("@ %d turn over\n", me) }
  :: atomic { !broken[me] && !crashed[me] && ist[me] == 1 && decided_all -> ist[me] = 2;
              rloc[HEIR] = FAR; printf("@ %d crossed the bridge\n", me) }
  od
}

/* The safety property: a requester (that has not failed) in the coupled region holds, for
 * each proposition, a Reply from a helper that stands at the providing state serving it, or
 * that helper failed during the stay (the verifier attributes that to the failure). The
 * inheritor, crossing the door for the failed requester, is held to the same. */
#define held(r, p) \
  (failed_ever[rhelper[(r) * 2 + (p)]] || \
   (hloc[rhelper[(r) * 2 + (p)]] == PROV && served[E(rhelper[(r) * 2 + (p)], r)] && \
    hreplied[E(rhelper[(r) * 2 + (p)], r)]))
#define down(a) (failed_ever[a] && !((a) < NR && rep[(a) % NR]))  /* failed and not back */
#define safe(r) (rloc[r] != DOOR || down(agent_of(r)) || (held(r, 0) && held(r, 1)))
/* No helper stays locked for a requester whose failure it knows (forget_failed unlocks it at
 * the Warning, which every agent receives within the detection bound). */
#define unlocked(h) \
  (failed_ever[h] || !((served[E(h, 0)] && kf[K(h, 0)]) || (served[E(h, 1)] && kf[K(h, 1)])))
/* At most one agent runs (or is about to run) the orphaned task. */
#define one_heir (nheirs <= 1)
/* Owner and inheritor: once the owner is back (it runs its task again from the Return on), an
 * inheritor (won, or walking to the bridge, or in the task) runs the task only while the Return
 * is on its way to it; after that only with the give-back pending, finishing the request it had
 * outstanding (no new one: look_ahead) and serving nobody. */
#define ret_to(x) (link[ftask * N + (x)]??[RET, _, _])
#define runs(x) (pinh[x] || (ist[x] != 0 && !gb[x]))
#define overlap_ok(x) (!runs(x) || ret_to(x))
#define one_runner \
  (ftask == NOBODY || !rep[ftask % NR] || \
   (overlap_ok(2) && overlap_ok(3) && overlap_ok(4) && overlap_ok(5)))
/* A helper locked for the inheritor's request after the task went back is on its way to the
 * providing state (it will Reply, and be released by a Confirm), or its Reply to the inheritor
 * or the inheritor's Confirm to it is on its way. */
#define released(h) \
  (heir == NOBODY || !gave[heir] || !served[E(h, HEIR)] || \
   (hloc[h] == GO && !hreplied[E(h, HEIR)]) || link[(h) * N + heir]??[REPLY, HEIR, _] || \
   link[heir * N + (h)]??[CONFIRM, HEIR, _])

/* A final state is one where every requester crossed (or failed, and its task was inherited
 * and the inheritor crossed) and every live helper is back on its own plan, serving nobody. */
#define home(h) (failed_ever[h] || (hloc[h] == HOME && !serving_any(h)))
#define finished ((rdone[0] || down(0)) && (rdone[1] || down(1) || REQUESTERS < 2) && \
                  (ftask == NOBODY || rdone[HEIR] || (rep[ftask % NR] && nheirs == 0)) && \
                  home(2) && home(3) && home(4) && home(5))
/* decide_failovers, an election without a winner: every agent elects again after T_u, in the
 * same tick (so the model does it for all of them in one step, once every message is in). */
#define reelect \
  (ftask != NOBODY && idle_links && known_by_all(ftask) && \
   (crashed[0] || (fd[0] && kh[0] == NOBODY)) && (crashed[1] || (fd[1] && kh[1] == NOBODY)) && \
   (crashed[2] || (fd[2] && kh[2] == NOBODY)) && (crashed[3] || (fd[3] && kh[3] == NOBODY)) && \
   (crashed[4] || (fd[4] && kh[4] == NOBODY)) && (crashed[5] || (fd[5] && kh[5] == NOBODY)))

active proctype Monitor() {
  byte me, i, cost;
  do
  :: atomic { !(safe(0) && safe(1) && safe(HEIR)) -> assert(false) }
  :: atomic { !(unlocked(2) && unlocked(3) && unlocked(4) && unlocked(5)) -> assert(false) }
  :: atomic { !one_heir -> assert(false) }
  :: atomic { !one_runner -> assert(false) }
  :: atomic { !(released(2) && released(3) && released(4) && released(5)) -> assert(false) }
  :: atomic { reelect -> printf("@ inheritance elected again\n");
              me = 0;
              do
              :: me < N -> if :: !crashed[me] -> ff[me] = 0; open_failover(ftask) :: else -> skip fi; me++
              :: else -> break
              od;
              me = 0; i = 0; cost = 0 }
  :: atomic { timeout -> assert(finished); break }
  od
}

init {
  atomic {
    byte a = 0;
    ftask = NOBODY;
    do :: a < N -> kh[a] = NOBODY; a++ :: else -> break od;
    run Agent(0); run Agent(1); run Agent(2); run Agent(3); run Agent(4); run Agent(5);
    run Walker(2); run Walker(3); run Walker(4); run Walker(5)
  }
}

/* Liveness: every request is answered, or its requester's failure is known. */
ltl answered_or_warned {
  [] (requested[0] -> <> (answered[0] || warned[0])) &&
  [] (requested[1] -> <> (answered[1] || warned[1])) &&
  [] (requested[HEIR] -> <> answered[HEIR])
}
