#!/usr/bin/env python3
"""Derives one invalid plan per violation code from Valid.json (made by
`rescueplan solve tests/data/validation/Scenario.json --out tests/data/validation/Valid.json`).
Run from this folder; the outputs are committed fixtures."""
import copy
import json

valid = json.load(open("Valid.json"))


def route(plan, vehicle):
    return next(r for r in plan["routes"] if r["vehicle"] == vehicle)


def make(name, change):
    plan = copy.deepcopy(valid)
    change(plan)
    with open(name + ".json", "w") as f:
        json.dump(plan, f, indent=2)
        f.write("\n")


make("TaskMissing", lambda p: route(p, "uav-1").__setitem__("tasks", []))
make("TaskDuplicated", lambda p: route(p, "uav-1")["tasks"].append("T1"))
make("TaskUnknown", lambda p: route(p, "uav-1")["tasks"].append("T9"))
make("VehicleUnknown", lambda p: route(p, "uav-1").__setitem__("vehicle", "uav-7"))
make("VehicleReused", lambda p: route(p, "ugv-1").__setitem__("vehicle", "uav-1"))
make("PayloadExceeded", lambda p: route(p, "ugv-1").__setitem__("vehicle", "uav-2"))


def stretch(p):
    r = route(p, "uav-1")
    r["path"][-1:-1] = [[-4900, 4900], [4900, 4900], [-4900, -4900]]


make("RangeExceeded", stretch)
make("PathNotAtBase", lambda p: route(p, "uav-1")["path"].__setitem__(0, [10, 10]))


def move_task_vertex(p):
    r = route(p, "uav-1")
    i = next(k for k, q in enumerate(r["path"]) if q == [4000.0, 0.0])
    r["path"][i] = [4000.0, 5.0]


make("TaskNotOnPath", move_task_vertex)


def out_of_bounds(p):
    r = route(p, "uav-1")
    i = next(k for k, q in enumerate(r["path"]) if q == [4000.0, 0.0])
    r["path"].insert(i + 1, [5100.0, 0.0])


make("OutOfBounds", out_of_bounds)


def through_obstacle(p):
    r = route(p, "uav-1")
    r["path"] = [[0.0, 0.0], [4000.0, 0.0]] + r["path"][r["path"].index([4000.0, 0.0]) + 1:]


make("Clearance", through_obstacle)
make("SummaryMismatch", lambda p: p["summary"].__setitem__("makespan_s", p["summary"]["makespan_s"] + 100.0))


def too_fast(p):
    r = route(p, "uav-1")
    r["times"] = [0.01 * k for k in range(len(r["path"]))]


make("TimesInvalid", too_fast)
