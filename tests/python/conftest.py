import numpy as np
import pytest


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)


def random_tank_curve(rng: np.random.Generator) -> np.ndarray:
    """A 4th-order curve from the entrance, rising first, then anywhere in the paper's tank."""
    lo, hi = np.array([-60.0, -40.0, 0.0]), np.array([60.0, 40.0, 30.0])
    points = [np.zeros(3), np.array([0.0, 0.0, rng.uniform(5, 30)])]
    points += [rng.uniform(lo, hi) for _ in range(3)]
    return np.array(points)
