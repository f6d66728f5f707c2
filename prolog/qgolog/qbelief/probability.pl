:- module(qgolog_qbelief_probability,
          [ probability_initial/4,      % +Scale, +Quality, +Options, -Belief
            prior_distribution/4,       % +Scale, +Quality, +Prior, -Dist
            uniform_distribution/3,     % +Low, +High, -Dist
            probability_counts/2,       % +Belief, -Dist
            probability_degrees/3,      % +Scale, +Belief, -Pairs
            probability_main/2,         % +Belief, -Quality
            probability_take/3,         % +Scale, +Belief0, -Belief
            probability_put/3,          % +Scale, +Belief0, -Belief
            probability_observe/5,      % +Scale, +Quality, +E, +Belief0, -Belief
            probability_take_may_fail/1, % +Belief
            probability_take_possible/1, % +Belief
            distribution_take/2,        % +Dist0, -Dist
            distribution_take_success/2, % +Dist0, -Dist
            distribution_put/2,         % +Dist0, -Dist
            distribution_mass_between/4 % +Dist, +Low, +High, -Mass
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The probability belief model: a distribution over counts

A column's belief is the term `pd(Dist, Main)`: Dist a list `Count-P`,
counts ascending, every P a positive exact rational, summing to 1; Main the
main belief.  Seen as quality q a column gets a prior over q's interval:
uniform by default, or one given with the option `prior(Pairs)`
(`Count-Weight`, weights numbers that sum to exactly 1 and are zero
outside q's interval; floats are read with rationalize/1).

Updates:

  - put: the whole distribution shifts up by one;
  - take (attempted): mass at N >= 1 moves to N-1, mass at 0 stays at 0
    (the take from a truly empty column fails and moves nothing);
  - observe(q) with noise E: Bayesian conditioning on seeing q, with the
    likelihood of qgolog_qbelief_noise (E = 0: restriction to q's interval,
    renormalised).

Degrees: the probability mass of each quality's interval, every quality in
scale order, plus a last pair `above-D` when mass D > 0 lies above the top
of the scale; they sum to 1.  Main belief: the largest degree; on a tie
the previous main belief when tied, else the lowest tied quality (after an
observation of q, ties go to q).

A take may fail iff P(0) > 0; it is possible (not certain to fail) iff
some count above 0 has positive probability.

The predicates distribution_take/2, distribution_take_success/2 and
distribution_put/2 work on any list `Count-Mass`, also on sub-probability
lists: distribution_take_success/2 drops the mass at 0
(the runs where the take fails) and shifts the rest down; it is what the
robust planner uses to follow the runs in which no move fails.

    ?- paper_scale(S), probability_initial(S, small, [], B0),
       probability_take(S, B0, B1).
    B0 = pd([1-1r4, 2-1r4, 3-1r4, 4-1r4], small),
    B1 = pd([0-1r4, 1-1r4, 2-1r4, 3-1r4], small).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).           % lambdas compiled, not copied per call
:- use_module(library(pairs)).
:- use_module(library(option)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/interval),
              [ mass_degrees/3,
                degrees_main/3,
                quality_bounds/4
              ]).

:- multifile prolog:message//1.

%!  probability_initial(+Scale, +Quality, +Options, -Belief) is det.
%
%   The belief of a column seen as Quality.  Options: `prior(Pairs)`.
%
%   @error qgolog(bad_prior(Prior, Why)) for a bad prior.

probability_initial(Scale, Quality, Options, pd(Dist, Quality)) :-
    must_be(list, Options),
    (   option(prior(Prior), Options)
    ->  prior_distribution(Scale, Quality, Prior, Dist)
    ;   quality_bounds(Scale, Quality, Low, High),
        uniform_distribution(Low, High, Dist)
    ).

%!  uniform_distribution(+Low:nonneg, +High:nonneg, -Dist) is det.
%
%   The uniform distribution over Low..High.

uniform_distribution(Low, High, Dist) :-
    must_be(nonneg, Low),
    must_be(nonneg, High),
    P is 1 rdiv (High - Low + 1),
    findall(N-P, between(Low, High, N), Dist).

%!  prior_distribution(+Scale, +Quality, +Prior, -Dist) is det.
%
%   Dist is Prior (a list `Count-Weight`) checked and made exact: counts
%   ascending, zero weights dropped.
%
%   @error qgolog(bad_prior(Prior, Why)) when Prior is not such a list, a
%   weight is negative, a count repeats, weight lies outside Quality's
%   interval, or the weights do not sum to 1.

prior_distribution(Scale, Quality, Prior, Dist) :-
    quality_bounds(Scale, Quality, QLow, QHigh),
    (   is_list(Prior),
        maplist(prior_entry, Prior)
    ->  true
    ;   bad_prior(Prior, not_pairs)
    ),
    maplist(exact_weight, Prior, Prior1),
    (   member(C-W, Prior1), W < 0
    ->  bad_prior(Prior, negative(C, W))
    ;   true
    ),
    pairs_keys(Prior1, Counts),
    (   msort(Counts, Sorted), append(_, [C1, C2|_], Sorted), C1 =:= C2
    ->  bad_prior(Prior, duplicate(C1))
    ;   true
    ),
    exclude(zero_weight, Prior1, Prior2),
    (   member(C-_, Prior2), ( C < QLow ; C > QHigh )
    ->  bad_prior(Prior, outside(C, Quality, QLow, QHigh))
    ;   true
    ),
    pairs_values(Prior2, Ws),
    sum_list(Ws, Sum),
    (   Sum =:= 1
    ->  keysort(Prior2, Dist)
    ;   bad_prior(Prior, sum(Sum))
    ).

prior_entry(C-W) :-
    integer(C),
    number(W).

exact_weight(C-W0, C-W) :-
    (   float(W0)
    ->  W is rationalize(W0)
    ;   W = W0
    ).

zero_weight(_-W) :-
    W =:= 0.

bad_prior(Prior, Why) :-
    throw(error(qgolog(bad_prior(Prior, Why)), _)).

%!  probability_counts(+Belief, -Dist) is det.

probability_counts(pd(Dist, _), Dist).

%!  probability_main(+Belief, -Quality) is det.

probability_main(pd(_, Main), Main).

%!  probability_degrees(+Scale, +Belief, -Pairs) is det.
%
%   The mass of each quality's interval (module documentation).

probability_degrees(Scale, pd(Dist, _), Pairs) :-
    mass_degrees(Scale, Dist, Pairs).

%!  distribution_take(+Dist0, -Dist) is det.
%
%   An attempted take: mass at 0 stays, the rest shifts down.

distribution_take(Dist0, Dist) :-
    maplist([N0-P, N-P]>>(N is max(0, N0 - 1)), Dist0, Dist1),
    merge_equal_counts(Dist1, Dist).

%!  distribution_take_success(+Dist0, -Dist) is det.
%
%   The runs in which a take succeeds: mass at 0 dropped, the rest
%   shifted down (a sub-probability list).

distribution_take_success(Dist0, Dist) :-
    exclude([N-_]>>(N =:= 0), Dist0, Dist1),
    maplist([N0-P, N-P]>>(N is N0 - 1), Dist1, Dist).

%!  distribution_put(+Dist0, -Dist) is det.

distribution_put(Dist0, Dist) :-
    maplist([N0-P, N-P]>>(N is N0 + 1), Dist0, Dist).

merge_equal_counts([], []).
merge_equal_counts([N-P0|Rest0], Dist) :-
    merge_equal_counts_(Rest0, N, P0, Dist).

merge_equal_counts_([], N, P, [N-P]).
merge_equal_counts_([M-Q|Rest], N, P0, Dist) :-
    (   M =:= N
    ->  P1 is P0 + Q,
        merge_equal_counts_(Rest, N, P1, Dist)
    ;   Dist = [N-P0|Dist1],
        merge_equal_counts_(Rest, M, Q, Dist1)
    ).

%!  distribution_mass_between(+Dist, +Low, +High, -Mass) is det.
%
%   The total mass of counts in Low..High.

distribution_mass_between(Dist, Low, High, Mass) :-
    foldl(add_between(Low, High), Dist, 0, Mass).

add_between(Low, High, N-P, M0, M) :-
    (   N >= Low, N =< High
    ->  M is M0 + P
    ;   M = M0
    ).

%!  probability_take(+Scale, +Belief0, -Belief) is det.
%
%   The belief after an attempted take.

probability_take(Scale, pd(Dist0, Main0), B) :-
    distribution_take(Dist0, Dist),
    with_main(Scale, Dist, Main0, B).

%!  probability_put(+Scale, +Belief0, -Belief) is det.

probability_put(Scale, pd(Dist0, Main0), B) :-
    distribution_put(Dist0, Dist),
    with_main(Scale, Dist, Main0, B).

with_main(Scale, Dist, Main0, pd(Dist, Main)) :-
    mass_degrees(Scale, Dist, Pairs),
    degrees_main(Pairs, Main0, Main).

%!  probability_observe(+Scale, +Quality, +E, +Belief0, -Belief) is det.
%
%   Bayesian conditioning on seeing Quality with border noise E.
%
%   @error qgolog(inconsistent_observation(Quality, Belief0)) when Quality
%   has probability 0 under Belief0.

probability_observe(Scale, Quality, E, B0, B) :-
    B0 = pd(Dist0, _),
    quality_bounds(Scale, Quality, _, _),
    maplist(joint_seen(Scale, E, Quality), Dist0, Joint0),
    exclude(zero_weight, Joint0, Joint),
    pairs_values(Joint, Ps),
    sum_list(Ps, Z),
    (   Z > 0
    ->  maplist(normalised(Z), Joint, Dist),
        with_main(Scale, Dist, Quality, B)
    ;   throw(error(qgolog(inconsistent_observation(Quality, B0)), _))
    ).

normalised(Z, N-P, N-Q) :-
    Q is P rdiv Z.

joint_seen(Scale, E, Quality, N-P, N-J) :-
    seen_likelihood(Scale, E, N, Quality, L),
    J is P * L.

%!  probability_take_may_fail(+Belief) is semidet.
%
%   The column is empty with positive probability.

probability_take_may_fail(pd([0-_|_], _)).

%!  probability_take_possible(+Belief) is semidet.
%
%   Some positive count has positive probability.

probability_take_possible(pd(Dist, _)) :-
    last(Dist, N-_),
    N > 0.

prolog:message(error(qgolog(bad_prior(Prior, Why)), _)) -->
    [ 'Bad prior ~q: '-[Prior] ],
    prior_why(Why).

prior_why(not_pairs) -->
    [ 'it must be a list of Count-Weight pairs with integer counts and numeric weights.' ].
prior_why(negative(C, W)) -->
    [ 'the weight ~q of count ~w is negative.'-[W, C] ].
prior_why(duplicate(C)) -->
    [ 'count ~w is given twice.'-[C] ].
prior_why(outside(C, Q, L, H)) -->
    [ 'count ~w has weight but lies outside the observed quality ~w (~w..~w).'-[C, Q, L, H] ].
prior_why(sum(S)) -->
    [ 'its weights sum to ~q, not 1.'-[S] ].
