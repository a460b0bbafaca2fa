"""stance: acyclic multi-contact motion planning for humanoid robots.

    import stance
    scenario = stance.load_scenario("scenarios/stairs.yaml")
    plan = stance.plan(scenario, progress=lambda p: print(p.nodes_generated))
    if plan.success:
        plan.write("stairs.json")
    again = stance.read_plan("stairs.json")
"""
from ._stance import Plan, PlanFile, Progress, Robot, Scenario, StopSource, __version__, load_scenario, plan, read_plan

__all__ = ["Plan", "PlanFile", "Progress", "Robot", "Scenario", "StopSource", "load_scenario", "plan", "read_plan",
           "__version__"]
