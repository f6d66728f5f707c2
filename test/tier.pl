:- module(test_tier,
          [ tier/1,                     % ?Tier
            tier_cases/3                % +Quick, +Full, -N
          ]).

:- use_module(library(error)).

/** <module> The two tiers of the test suite

`./dev test` (swipl test/run_tests.pl) runs the quick tier: every
property is checked, on a seeded sample of cases small enough that the
whole suite stays well under two minutes on two cores.  `./dev test
--full` (swipl test/run_tests.pl --full) runs the full tier: the same
tests on all their cases (exhaustive sweeps, thousands of random
cases).  The runner sets the flag `qgolog_test_tier`; a test file loaded
on its own (without the runner) is in the quick tier.
*/

%!  tier(?Tier) is det.
%
%   Tier is `quick` or `full`, the tier of this run.

tier(Tier) :-
    (   current_prolog_flag(qgolog_test_tier, T0),
        T0 == full
    ->  T = full
    ;   T = quick
    ),
    Tier = T.

%!  tier_cases(+Quick:nonneg, +Full:nonneg, -N:nonneg) is det.
%
%   N is Quick in the quick tier and Full in the full tier: how many
%   cases a test draws.  The quick cases are the first ones of the full
%   run (same seeds), so a failure seen quickly is seen in full too.

tier_cases(Quick, Full, N) :-
    must_be(nonneg, Quick),
    must_be(nonneg, Full),
    tier(Tier),
    (   Tier == full
    ->  N = Full
    ;   N = Quick
    ).
