"""Gymnasium environments of mobmanip (docs/python.md, "Gymnasium").

``import mobmanip`` calls register_envs(), which registers the ``mobmanip/`` ids when Gymnasium is
installed (and does nothing without it: the rest of the package does not need Gymnasium).
"""

ENV_IDS = ()


def register_envs() -> None:
    """Registers the mobmanip/ environments with Gymnasium, when Gymnasium is installed."""
    try:
        import gymnasium  # noqa: F401
    except ImportError:
        return
