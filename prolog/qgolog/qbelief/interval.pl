:- module(qgolog_qbelief_interval,
          [ interval_initial/3,         % +Scale, +Quality, -Belief
            interval_degrees/3,         % +Scale, +Belief, -Pairs
            interval_main/2,            % +Belief, -Quality
            interval_take/3,            % +Scale, +Belief0, -Belief
            interval_put/3,             % +Scale, +Belief0, -Belief
            interval_observe/5,         % +Scale, +Quality, +E, +Belief0, -Belief
            interval_take_may_fail/1,   % +Belief
            interval_take_possible/1,   % +Belief
            interval_counts/3,          % +Belief, -Low, -High
            mass_degrees/3,             % +Scale, +CountMass, -Pairs
            degrees_main/3,             % +Pairs, +Main0, -Main
            quality_bounds/4            % +Scale, +Quality, -Low, -High
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The interval belief model: the set of counts still possible

A column's belief is the term `iv(Low, High, Main)`: the true count is one
of Low..High (always a contiguous interval, see below) and Main is the main
belief.  Seen as quality q, a column is `iv(QLow, QHigh, q)`.

Updates, for the *attempted* move (the robot does not notice a failure):

  - put: every count goes up by one, `Low+1..High+1`;
  - take: a count N >= 1 becomes N-1; a count 0 stays 0 (the take fails
    and moves nothing).  So from Low..High with Low > 0 the set becomes
    `Low-1..High-1`; with Low = 0 it is `{0} u 0..High-1 = 0..max(0,High-1)`;
  - observe(q) with noise E: keep the counts N for which seeing q has
    positive probability (qgolog_qbelief_noise): q's interval, widened by one
    count at each side that has a neighbouring quality when E > 0, and
    unbounded upwards when q is the top quality (counts above the top are
    seen as the top).  The result is an interval again.

Counts may exceed the top of the scale (13 blocks on the paper's scale):
they belong to no quality.

Degrees (the choice made here): the fraction of the possible counts that
lie in each quality's interval, as if each possible count were equally
likely.  Pairs list every quality of the scale in order; when some
possible counts lie above the top of the scale a last pair `above-D` is
added, so the degrees always sum to 1.

Main belief: the quality (or `above`) of largest degree; on a tie the
previous main belief when it is among the tied ones, else the lowest of
the tied qualities (toward zero: the cautious reading for the take
precondition).

A take may fail iff 0 is possible (Low = 0); a take is possible (not
certain to fail) iff High > 0.

    ?- paper_scale(S), interval_initial(S, small, B0), interval_take(S, B0, B1).
    B0 = iv(1, 4, small), B1 = iv(0, 3, small).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).

:- multifile prolog:message//1.

%!  quality_bounds(+Scale, +Quality, -Low, -High) is det.
%
%   The interval of Quality on Scale.
%
%   @error qgolog(unknown_quality(Quality, Names)) if Scale has no Quality.

quality_bounds(Scale, Quality, Low, High) :-
    (   atom(Quality),
        scale_quality_interval(Scale, Quality, Low0, High0)
    ->  Low = Low0,
        High = High0
    ;   scale_quality_names(Scale, Names),
        throw(error(qgolog(unknown_quality(Quality, Names)), _))
    ).

%!  interval_initial(+Scale, +Quality, -Belief) is det.
%
%   The belief of a column seen as Quality: its whole interval.

interval_initial(Scale, Quality, iv(Low, High, Quality)) :-
    quality_bounds(Scale, Quality, Low, High).

%!  interval_counts(+Belief, -Low, -High) is det.

interval_counts(iv(Low, High, _), Low, High).

%!  interval_main(+Belief, -Quality) is det.

interval_main(iv(_, _, Main), Main).

%!  mass_degrees(+Scale, +CountMass, -Pairs) is det.
%
%   CountMass is a list `Count-Mass`; Pairs is `Quality-Degree` with the
%   total mass of each quality's interval, every quality in scale order,
%   plus `above-D` when mass D > 0 lies above the top of the scale.

mass_degrees(Scale, CountMass, Pairs) :-
    scale_top_count(Scale, Top),
    findall(Q-D,
            ( member(q(Q, Low, High), Scale.qualities),
              mass_between(CountMass, Low, High, D)
            ),
            Pairs0),
    Above is Top + 1,
    mass_between(CountMass, Above, inf, DA),
    (   DA > 0
    ->  append(Pairs0, [above-DA], Pairs)
    ;   Pairs = Pairs0
    ).

mass_between(CountMass, Low, High, Mass) :-
    foldl(add_mass_between(Low, High), CountMass, 0, Mass).

add_mass_between(Low, High, N-M, S0, S) :-
    (   N >= Low, ( High == inf ; N =< High )
    ->  S is S0 + M
    ;   S = S0
    ).

%!  degrees_main(+Pairs, +Main0, -Main) is det.
%
%   Main is the quality of largest degree in Pairs; on a tie Main0 when it
%   is among the tied qualities, else the first (lowest) tied one.

degrees_main(Pairs, Main0, Main) :-
    pairs_values(Pairs, Ds),
    max_list(Ds, Max),
    include(degree_equal(Max), Pairs, Tied),
    pairs_keys(Tied, TiedQs),
    (   memberchk(Main0, TiedQs)
    ->  Main = Main0
    ;   TiedQs = [Main|_]
    ).

degree_equal(Max, _-D) :-
    D =:= Max.

%!  interval_degrees(+Scale, +Belief, -Pairs) is det.
%
%   The fraction of possible counts in each quality's interval (see the
%   module documentation), exact rationals.

interval_degrees(Scale, iv(Low, High, _), Pairs) :-
    W is High - Low + 1,
    Mass is 1 rdiv W,
    findall(N-Mass, between(Low, High, N), CountMass),
    mass_degrees(Scale, CountMass, Pairs).

%!  interval_take(+Scale, +Belief0, -Belief) is det.
%
%   The belief after an attempted take (which fails when the column is
%   truly empty).

interval_take(Scale, iv(Low0, High0, Main0), B) :-
    (   Low0 > 0
    ->  Low is Low0 - 1,
        High is High0 - 1
    ;   Low = 0,
        High is max(0, High0 - 1)
    ),
    interval_with_main(Scale, Low, High, Main0, B).

%!  interval_put(+Scale, +Belief0, -Belief) is det.
%
%   The belief after a block is put on the column.

interval_put(Scale, iv(Low0, High0, Main0), B) :-
    Low is Low0 + 1,
    High is High0 + 1,
    interval_with_main(Scale, Low, High, Main0, B).

interval_with_main(Scale, Low, High, Main0, iv(Low, High, Main)) :-
    interval_degrees(Scale, iv(Low, High, Main0), Pairs),
    degrees_main(Pairs, Main0, Main).

%!  interval_observe(+Scale, +Quality, +E, +Belief0, -Belief) is det.
%
%   Condition on seeing Quality with border noise E (exact rational in
%   [0,1/2)): intersect with the counts that can be seen as Quality.  On a
%   tie the main belief goes to Quality.
%
%   @error qgolog(inconsistent_observation(Quality, Belief0)) when no
%   possible count can be seen as Quality.

interval_observe(Scale, Quality, E, B0, B) :-
    B0 = iv(Low0, High0, _),
    quality_bounds(Scale, Quality, QLow, QHigh),
    scale_top_count(Scale, Top),
    (   E > 0, QLow > 0
    ->  SLow is QLow - 1
    ;   SLow = QLow
    ),
    (   QHigh =:= Top
    ->  SHigh = High0
    ;   E > 0
    ->  SHigh is QHigh + 1
    ;   SHigh = QHigh
    ),
    Low is max(Low0, SLow),
    High is min(High0, SHigh),
    (   Low =< High
    ->  interval_with_main(Scale, Low, High, Quality, B)
    ;   throw(error(qgolog(inconsistent_observation(Quality, B0)), _))
    ).

%!  interval_take_may_fail(+Belief) is semidet.
%
%   0 is a possible count: a take may find the column empty.

interval_take_may_fail(iv(0, _, _)).

%!  interval_take_possible(+Belief) is semidet.
%
%   Some possible count is positive: a take is not certain to fail.

interval_take_possible(iv(_, High, _)) :-
    High > 0.

prolog:message(error(qgolog(inconsistent_observation(Quality, Belief)), _)) -->
    [ 'Observation ~w is impossible under the belief ~q.'-[Quality, Belief] ].
