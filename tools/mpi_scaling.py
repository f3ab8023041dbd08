#!/usr/bin/env python3
"""The speed-up of an MPI study at N ranks, from one measured MPI run (README, "Studies on a
cluster"). Usage:

    tools/mpi_scaling.py REPORT.json [--coordinator-us 70] [--ranks 16,64,256,1024]

REPORT.json is `mpctuner study ... --json` of a study run under mpirun. Its "execution" section
gives every round (the requests the study can issue at once) with each request's evaluation time
on its rank, and rank 0's time per request. The model replays each round with N - 1 evaluator
ranks fed as MpiCluster feeds them (two requests in flight per rank, the next one handed out when
rank 0 has handled an outcome), and rank 0 as a single server that spends its time per request on
each outcome. The study's serial rest (its set-up, the closed loops stored for the charts at the
end) is the measured wall time minus the replayed rounds at the measured rank count, and does not
shrink. The 10x study repeats every request of every round ten times (ten times the candidates,
the same distribution of work).

--coordinator-us overrides rank 0's time per request: the report's figure is measured while rank
0 mostly waits (cold caches, a shared core), above what a saturated rank 0 spends
(bench/MpiCoordinator.cpp)."""
import argparse
import heapq
import json


def replay(durations, evaluators, coordinator, in_flight=2):
    """Wall time of one round: `durations` in the order the study issues them."""
    nxt = 0
    queues = [[] for _ in range(evaluators)]
    busy = [False] * evaluators
    events = []  # (finish time, rank)
    for w in range(evaluators):
        for _ in range(in_flight):
            if nxt < len(durations):
                queues[w].append(durations[nxt])
                nxt += 1
        if queues[w]:
            heapq.heappush(events, (queues[w].pop(0), w))
            busy[w] = True
    rank0 = 0.0
    end = 0.0
    while events:
        t, w = heapq.heappop(events)
        if queues[w]:
            heapq.heappush(events, (t + queues[w].pop(0), w))
        else:
            busy[w] = False
        rank0 = max(rank0, t) + coordinator  # rank 0 handles the outcome, then hands out the next
        end = max(end, rank0)
        if nxt < len(durations):
            if busy[w]:
                queues[w].append(durations[nxt])
            else:
                heapq.heappush(events, (rank0 + durations[nxt], w))
                busy[w] = True
            nxt += 1
    return end


def study_time(rounds, evaluators, coordinator):
    return sum(replay(r, evaluators, coordinator) for r in rounds)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("report")
    ap.add_argument("--coordinator-us", type=float, default=None)
    ap.add_argument("--ranks", default="16,64,256,1024")
    a = ap.parse_args()
    rep = json.load(open(a.report))
    ex = rep["execution"]
    rounds = ex["rounds"]
    measured_coord = ex["coordinator_seconds_per_request"]
    coord = a.coordinator_us * 1e-6 if a.coordinator_us is not None else measured_coord
    ranks_measured = ex["ranks"]
    requests = [d for r in rounds for d in r]
    mean = sum(requests) / len(requests)
    serial = max(0.0, rep["wall_seconds"] - study_time(rounds, ranks_measured - 1, measured_coord))
    print(f"measured: {ranks_measured} ranks, {rep['wall_seconds']:.1f} s wall, {len(requests)} requests in "
          f"{len(rounds)} rounds (widest {max(len(r) for r in rounds)}), mean evaluation {1e3 * mean:.1f} ms, "
          f"longest {1e3 * max(requests):.0f} ms")
    print(f"rank 0: {1e6 * measured_coord:.0f} us per request measured, {1e6 * coord:.0f} us used; "
          f"{ex['bytes_per_request']:.0f} B per request, {ex['bytes_per_outcome']:.0f} B per outcome; "
          f"serial rest {serial:.1f} s")
    print(f"rank 0 saturates at about {mean / coord:.0f} evaluator ranks (mean evaluation / time per request)")
    for name, rs in (("this study", rounds), ("10x candidates", [r * 10 for r in rounds])):
        one = serial + study_time(rs, 1, coord)
        print(f"{name}: 1 evaluator rank {one:.0f} s")
        for n in [int(x) for x in a.ranks.split(",")]:
            t = serial + study_time(rs, n - 1, coord)
            t0 = study_time(rs, n - 1, 0.0) + serial  # the same with a rank 0 that costs nothing
            print(f"  {n:5d} ranks: {t:8.2f} s, speed-up {one / t:6.1f} over one evaluator rank "
                  f"(with a free rank 0: {one / t0:6.1f})")


if __name__ == "__main__":
    main()
