# Mutants that no test can kill because they compute what the module computes (benchmarks/mutation.py
# subtracts them from the mutants run).  Key: operator#occurrence@line:column, as the results name them.
phase4:
  - mutant: ReplaceUnaryOperator_USub_Invert#1@78:49
    why: '`reshape(~1)` is `reshape(-2)`: numpy (2.x) reads any negative size as the one unknown dimension, like -1'
  - mutant: ReplaceUnaryOperator_USub_Invert#3@80:54
    why: 'the same `reshape(-2)` for `original`'
kinetics:
  - mutant: ReplaceTrueWithFalse#7@104:12
    why: '`@njit(cache=False)` on attach_gate2: the on-disk cache only keeps the compiled code between processes; the function computes the same'
events:
  - mutant: ReplaceTrueWithFalse#0@41:12
    why: '`@njit(cache=False)` on detach: the on-disk cache only keeps the compiled code between processes; the function computes the same'
  - mutant: ReplaceComparisonOperator_Eq_GtE#2@71:29
    why: '`flg[F_ROLLER] >= 1` for `== 1`: pack sets the flag to 1 (roller grip) or 0 and nothing else writes it, so the two agree on every state'
size_effect:
  - mutant: ReplaceBinaryOperator_BitOr_Add#0@185:48
    why: 'the annotation `paper_slope: dict + None`: the module has `from __future__ import annotations`, so no annotation is ever evaluated'
peaks:
  - mutant: ReplaceBinaryOperator_BitOr_LShift#1@283:12
    why: 'the annotation `by: str << Sequence[str] | None`: the module has `from __future__ import annotations`, so no annotation is ever evaluated'
  - mutant: ReplaceBinaryOperator_BitOr_Add#2@283:28
    why: 'the same annotation of `by` (`... + None`), never evaluated'
  - mutant: ReplaceBinaryOperator_BitOr_LShift#2@283:28
    why: 'the same annotation of `by` (`... << None`), never evaluated'
  - mutant: ReplaceComparisonOperator_Gt_NotEq#2@265:62
    why: '`n != 0` for `n > 0`: n is the number of trajectories (a length), never negative'
