"""stance: acyclic multi-contact motion planning for humanoid robots.

    import stance
    scenario = stance.load_scenario("scenarios/stairs.yaml")
    plan = stance.plan(scenario, progress=lambda p: print(p.nodes_generated))
    if plan.success:
        plan.write("stairs.json")
"""
from ._stance import Plan, Progress, Robot, Scenario, StopSource, __version__, load_scenario, plan

__all__ = ["Plan", "Progress", "Robot", "Scenario", "StopSource", "load_scenario", "plan", "__version__"]
