#!/usr/bin/env python3
"""Derives one invalid plan (or scenario variant) per mission violation code from MissionValid.json (made by
`rescueplan solve tests/data/validation/MissionScenario.json --objective latency --smooth none`, with
method.certificate removed). Run from this folder; the outputs are committed fixtures."""
import copy
import json

valid = json.load(open("MissionValid.json"))
scenario = json.load(open("MissionScenario.json"))


def dump(name, value):
    with open(name + ".json", "w") as f:
        json.dump(value, f, indent=2)
        f.write("\n")


def plan(name, change):
    p = copy.deepcopy(valid)
    change(p["routes"][0], p)
    dump(name, p)


def variant(name, change):
    s = copy.deepcopy(scenario)
    change(s)
    dump(name, s)


# The plan reaches T3 at 310.3 s: a deadline of 300 s is missed.
variant("MissionScenarioTightDeadline", lambda s: s["tasks"][2].__setitem__("deadline", 300))
# Three sorties where the type allows two.
variant("MissionScenarioTwoSorties", lambda s: s["vehicle_types"][0].__setitem__("sorties", 2))
# The first sortie flies 4302.8 m; a 3500 m range holds for the second only.
variant("MissionScenarioShortRange", lambda s: s["vehicle_types"][0].__setitem__("range", 3500))


def unclose(route, p):
    # Drop the base between the first and second sortie: T3 -> T1 directly.
    route["path"].pop(3)


plan("MissionSortieNotClosed", unclose)
plan("MissionSortiesInvalid", lambda r, p: r.__setitem__("sorties", [["T4"], ["T1"], ["T2"]]))
plan("MissionArrivalsMismatch", lambda r, p: r["arrivals"].__setitem__(1, r["arrivals"][1] + 50.0))
# T1 and T2 (3 kg each) in one sortie of a 5 kg drone; the path still passes the base between them.
plan("MissionPayloadExceeded", lambda r, p: r.__setitem__("sorties", [["T4", "T3"], ["T1", "T2"]]))
plan("MissionLatencyMismatch",
     lambda r, p: p["summary"].__setitem__("weighted_latency_s", p["summary"]["weighted_latency_s"] + 100.0))
plan("MissionLateTasksMismatch", lambda r, p: p["summary"].__setitem__("late_tasks", 1))
