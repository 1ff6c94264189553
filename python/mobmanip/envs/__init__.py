"""Gymnasium environments of mobmanip (docs/python-envs.md).

``import mobmanip`` calls register_envs(), which registers the ``mobmanip/`` ids when Gymnasium is
installed (and does nothing without it: the rest of the package does not need Gymnasium). The environment
classes themselves are imported only when one is made (``gymnasium.make("mobmanip/DriveRough-v0")``), or
from their modules: ``mobmanip.envs.reach`` (ReachTargetEnv, DriveReachEnv) and ``mobmanip.envs.drive``
(DriveRoughEnv, ClimbStepEnv).
"""

# id, entry point, step limit (the environment's own default is the same)
_ENVS = (
    ("mobmanip/ReachTarget-v0", "mobmanip.envs.reach:ReachTargetEnv", 300),
    ("mobmanip/DriveRough-v0", "mobmanip.envs.drive:DriveRoughEnv", 3000),
    ("mobmanip/ClimbStep-v0", "mobmanip.envs.drive:ClimbStepEnv", 1500),
    ("mobmanip/DriveReach-v0", "mobmanip.envs.reach:DriveReachEnv", 3000),
)

ENV_IDS = tuple(e[0] for e in _ENVS)


def register_envs() -> None:
    """Registers the mobmanip/ environments with Gymnasium, when Gymnasium is installed."""
    try:
        import gymnasium
    except ImportError:
        return
    for env_id, entry_point, steps in _ENVS:
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry_point, max_episode_steps=steps)
