"""Repeated stratified training subsets against one fixed, held-out test set."""

from __future__ import annotations

from dataclasses import dataclass
from numbers import Integral, Real

import numpy as np

from topotrack._validation import ParameterError, check_integer, check_labels, check_seed

__all__ = ["HeldOutSplits", "held_out_splits"]


@dataclass(frozen=True)
class HeldOutSplits:
    """A fixed test set and, per training size and repeat, a training subset of the rest.

    Attributes
    ----------
    test : (n_test,) ndarray of int
        Indices of the held-out test samples, sorted.
    pool : (n_pool,) ndarray of int
        Indices of all other samples, from which training sets are drawn.
    train_sizes : tuple of int
        The training-set sizes, increasing.
    n_repeats : int
        Training subsets per size.
    train : dict of (int, int) to ndarray of int
        ``train[(size, repeat)]``: sorted indices of that training set.
    """

    test: np.ndarray
    pool: np.ndarray
    train_sizes: tuple
    n_repeats: int
    train: dict

    def check_labels(self, y, name="y"):
        """``y`` (the labels these splits index) as an array if every index is inside it."""
        y = check_labels(y, name)
        if y.ndim != 1:
            raise ParameterError(f"{name} must be 1-D (one label per sample), got shape "
                                 f"{y.shape}")  # fmt: skip
        largest = max(int(self.test.max(initial=-1)), int(self.pool.max(initial=-1)))
        if largest >= y.size:
            raise ParameterError(f"{name} must hold a label for every sample the splits index "
                                 f"(at least {largest + 1}), got {y.size}")  # fmt: skip
        return y

    def tasks(self):
        """The ``(size, repeat)`` keys in a fixed order (size, then repeat)."""
        return [(s, r) for s in self.train_sizes for r in range(self.n_repeats)]


def _stratified_sample(indices, y, size, rng):
    """``size`` indices drawn without replacement, class proportions kept (largest remainder)."""
    labels = y[indices]
    classes, counts = np.unique(labels, return_counts=True)
    quota = size * counts / counts.sum()
    take = np.floor(quota).astype(int)
    short = size - take.sum()
    order = np.argsort(-(quota - take), kind="stable")
    take[order[:short]] += 1
    # Every class present whenever the size allows it (tiny training sets need both classes).
    if size >= classes.size:
        for k in np.flatnonzero(take == 0):
            donor = int(np.argmax(take))
            take[donor] -= 1
            take[k] += 1
    chosen = [
        rng.choice(indices[labels == c], size=n, replace=False)
        for c, n in zip(classes, take, strict=True)
    ]
    return np.sort(np.concatenate(chosen))


def held_out_splits(y, *, train_sizes, n_repeats=10, test_size=0.3, seed=0):
    """Draw one stratified test set, then stratified training subsets of the remainder.

    The test set is the same for every training size and repeat, so the
    learning curves of all models and feature sets are measured on the same
    samples; only the training set varies. Training sets of one repeat are
    drawn independently per size (they are not nested).

    Parameters
    ----------
    y : (n_samples,) array-like
        Class labels.
    train_sizes : sequence of int
        Training-set sizes, each at least the number of classes and at most
        the number of samples left after the test set.
    n_repeats : int, default=10
        Random training subsets per size.
    test_size : float or int, default=0.3
        Fraction of the samples (in (0, 1)) or number of samples held out.
    seed : int, default=0
        Seed of the :class:`numpy.random.Generator` that draws every split.

    Returns
    -------
    HeldOutSplits

    Examples
    --------
    >>> y = np.repeat([0, 1], 10)
    >>> splits = held_out_splits(y, train_sizes=[4, 8], n_repeats=2, test_size=0.5, seed=0)
    >>> len(splits.test), np.bincount(y[splits.test]).tolist()
    (10, [5, 5])
    >>> np.bincount(y[splits.train[(4, 1)]]).tolist()
    [2, 2]
    """
    y = np.asarray(y)
    if y.ndim != 1 or y.size == 0:
        raise ValueError(f"y must be a non-empty 1-D array of labels; got shape {y.shape}")
    n = y.size
    n_classes = np.unique(y).size
    if n_classes < 2:
        raise ValueError(f"y must hold at least 2 classes; got {n_classes}")
    if isinstance(test_size, Integral) and not isinstance(test_size, bool):
        n_test = int(test_size)
    elif isinstance(test_size, Real) and 0 < test_size < 1:
        n_test = int(round(test_size * n))
    else:
        raise ValueError(
            f"test_size must be a fraction in (0, 1) or a number of samples; got {test_size!r}"
        )
    if not n_classes <= n_test <= n - n_classes:
        raise ValueError(
            f"test_size must leave at least {n_classes} samples on each side of the split; "
            f"got {n_test} test samples out of {n}"
        )
    check_integer(n_repeats, "n_repeats", minimum=1)
    if isinstance(train_sizes, (str, bytes)):
        raise ParameterError(f"train_sizes must be a sequence of integers, got {train_sizes!r}")
    sizes = np.atleast_1d(np.asarray(train_sizes, dtype=object))
    if sizes.ndim != 1:
        raise ParameterError(f"train_sizes must be a 1-D sequence of integers, got shape "
                             f"{sizes.shape}")  # fmt: skip
    sizes = tuple(check_integer(s, f"train_sizes[{i}]") for i, s in enumerate(sizes))
    n_pool = n - n_test
    if not sizes or any(s < n_classes or s > n_pool for s in sizes):
        raise ValueError(
            f"train_sizes must lie in [{n_classes}, {n_pool}] (classes, samples left after the "
            f"test set); got {list(sizes)}"
        )
    if list(sizes) != sorted(set(sizes)):
        raise ValueError(f"train_sizes must be increasing and distinct; got {list(sizes)}")
    rng = np.random.default_rng(check_seed(seed))
    everything = np.arange(n)
    test = _stratified_sample(everything, y, n_test, rng)
    pool = np.setdiff1d(everything, test)
    train = {
        (s, r): _stratified_sample(pool, y, s, rng) for s in sizes for r in range(n_repeats)
    }
    return HeldOutSplits(
        test=test, pool=pool, train_sizes=sizes, n_repeats=int(n_repeats), train=train
    )
