:- module(qgolog_blocks_optimal,
          [ optimal_plan/5,             % +Scale, +Observed, +Goal, -Plan, -Reached
            optimal_plan/6,             % +Scale, +Observed, +Goal, -Plan, -Reached, -Method
            closeness_lower_bound/4,    % +Scale, +Observed, +Goal, -Bound
            scenario_columns_check/3    % +Scale, +Observed, +Goal
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Optimal planner for the moving-blocks domain (paper model)

The joint state is a vector of column beliefs pb(P, Main) (qgolog_qbelief_paper),
but the columns are tied together only by the moves: move(X,Y) pairs one
*take* of column X with one *put* of column Y.  So a plan is, per column,
a word over {t, p} that its own small automaton accepts (a take needs a
main belief other than zero; a put at the top prototype is absorbed),
and the words must be *interleavable*: at every step one column does its
next t and another column its next p.  The planner reasons per column and
over a few sums, not over joint states.

Per column (type = observed quality and goal, computed once with the
model) we know: `Cap`, the takes possible straight down from the start;
`Up`, the puts until the top saturates; the interval `Lo..Hi` of net
changes d (from -Cap to Up, no absorbed put) after which the goal test
holds; whether the goal holds at the saturated top (`Sink`: the column
can absorb any number of puts); and, from the top belief, the interval
`MMin..MMax` of takes after which the goal holds.

**1. Monotone plans.**  Let F+ = sum of max(Lo,0) (puts some column must
receive) and F- = sum of max(-Hi,0) (takes some column must give).  Every
plan has at least max(F+, F-) moves, since it has as many puts as takes
and absorbed puts only lower the sum of positions.  If sum Lo =< 0 and
(sum Hi >= 0 or some column is a Sink) there are net changes d_i in
Lo_i..Hi_i (Sinks: any d >= Lo) summing to zero with exactly
max(F+,F-) positive parts: keep every d_i as close to 0 as allowed, then
spread the missing takes (or puts) over the columns with room.  Every
column is then a pure giver (t^k), a pure taker (p^k) or untouched, so
ANY pairing of the givers' takes with the takers' puts is a valid
sequence (a giver and a taker are different columns; a giver going
straight down keeps a non-zero main belief down to its floor, which
is where Lo stops).  This plan is optimal.

**2. Unreachable for lack of blocks.**  Takes stop at the floor and puts
never create blocks, so the sum of positions never grows; if sum Lo > 0
no plan reaches the goal.

**3. One absorbing column (sum Lo =< 0, sum Hi < 0, no Sink).**  Some
blocks must be destroyed, which happens only by puts on a column at the
top, and that column must come down again.  Pick a column X: it is
raised by r = Up_X puts, absorbs k >= 0 more (phase 1), then gives m
blocks, MMin_X =< m =< MMax_X (phase 2).  Every other column i gets a
net change d_i in Lo_i..Hi_i and may *lend* e_i blocks: it gives them to
X in phase 1 and gets them back from X in phase 2 (word t^a p^b).  With
G = sum max(0,-d_i), P = sum max(0,d_i), E = sum e_i, the counts balance
iff P + E >= m and G >= P - m + r (k >= 0), and lending is possible iff
G + E =< sum Cap_i; the plan has G + E + m moves.  For fixed m this is
minimal with P as large as useful (P = max(F+, min(m, F+ + up room))),
then G = max(F-, P-m+r), E = max(0, m-P).  Interleaving is always
possible: phase 1 pairs the others' takes (all of them when E > 0) with
puts on X; if E = 0 the remaining takes of pure givers pair with puts
of pure takers; phase 2 pairs X's takes with the remaining puts.  Each
column's takes come before its puts, as its word says.  This is the
shape of the DESIGN example (S Z S L S -> S Z Z S S, 14 moves: X is
column 4, columns 1 and 5 lend 2 blocks each).  The minimum is taken
over the column types of X and over m.  Minimality *within* this
shape is argued above; that no plan with several absorbing columns (or
several absorbing rounds) is ever shorter is not proven here, it is
checked against the brute-force planner (qgolog_blocks_brute) on
thousands of random cases, with no counterexample (method 5 proves its
plans against a bound on every plan).

**4. Over column types** (qgolog_blocks_optimal_types).  The unreachable
goals' closest situation, and goals that need more than shapes 1 and 3,
are next reasoned over the column types (observed quality x goal, at
most Q x Q of them) with their counts: a lower bound on every plan (the
closeness and the takes of the columns' ends, with sum of position
changes =< 0, a knapsack over the types solved exactly: LP, then a
search over deviations from it whose size depends on the scale only)
and a plan of one-turn words that destroys no block and meets it.  Work
linear in the columns.  It covers the goals the believed blocks cannot
reach for lack of blocks, at any number of columns.

**5. Destroying blocks, over column types**
(qgolog_blocks_optimal_destroy).  When the plan must destroy blocks: a
lower bound on every plan, per type of the column of the last absorbed
put (it is at the top then, so the others' lowest positions bound the
blocks destroyed; the takes of all columns, and the absorbed puts plus
that column's way up and down, bound the length: two knapsacks over the
types with a window on the sum of position changes), and a plan of one
absorbing column (p^r, absorbed puts, then takes, maybe a few puts
back), lenders and one-turn words meeting it.  Linear in the columns.
It covers, for instance, every column seen large with goal zero at any
size, and most unreachable goals that must destroy blocks.

**6. Every goal zero, a relay** (qgolog_blocks_optimal_relay).  On the
paper scale's shape with every goal zero and 2, 6 or 10 columns seen
zero (too few to take the last absorbing column's blocks), the closest
situation has one failing column ending on a tie from below; its
plans need a column that comes down to 1, takes two blocks back and
gives them on.  That module proves the minimum (one failing column,
its distance, and T - (s_max - 1) + min(z + 3, 11) moves) and builds a
plan of that length, linear in the columns.

**7. Per-column methods, for small scenarios.**  When no type-level
plan meets its bound (a word of two turns is needed, or the last
absorbing column must end on a tie from below), qgolog_blocks_words
chooses one word per column with at most one turn, checks that the
words interleave (a two-machine flow shop, Johnson's rule) and proves
the plan optimal by meeting a lower bound that holds for every plan.
When it cannot (the bound is not tight, or a word needs two turns), an
exact breadth-first search over joint states answers
(qgolog_blocks_optimal_search), reduced by symmetry and stopped at a
proven lower bound on closeness; when no column can give at all it
answers at once.  Up to 8 columns these two answer instead of the
type-level methods (words, then search), so that the plans of small
scenarios - the experiments' multisets - stay what they were.

optimal_plan/6 also returns the Method used: monotone, absorbing,
relay, types, destroying, words, search or stuck.

**Sizes.**  Shapes 1, 3 (qgolog_blocks_optimal_shapes), the relay and
the type-level methods take time and memory linear in the columns (bench/bench_optimal.pl, docs/PLANNERS.md).  The
words solver grows quadratically with the columns and the exact search
exponentially, so a scenario that only they can answer is refused up
front beyond 64 columns (words) or 8 columns (search), with an error
naming the limit and the reason.

    ?- paper_scale(S), optimal_plan(S, [small,zero,small,large,small],
                                     [small,zero,zero,small,small], P, R),
       length(P, N).
    N = 14, R = true.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/words), [words_plan/5]).
:- use_module(library(qgolog/blocks/plan_bound)).
:- use_module(library(qgolog/blocks/optimal_types)).
:- use_module(library(qgolog/blocks/optimal_shapes)).
:- use_module(library(qgolog/blocks/optimal_destroy)).
:- use_module(library(qgolog/blocks/optimal_search)).
:- use_module(library(qgolog/blocks/optimal_relay)).

:- multifile prolog:message//1.

%!  optimal_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!               -Plan:list, -Reached:boolean) is det.
%
%   Plan is a shortest list of move(From, To) after which every column's
%   goal test holds (Reached = true); if there is none, a shortest plan
%   to the closest reachable situation (Reached = false): most columns
%   whose goal holds, then smallest sum of index distances between main
%   belief and goal, then fewest moves.
%
%   @error qgolog(column_count_mismatch(NObserved, NGoal)) if the lists
%          differ in length.
%   @error qgolog(unknown_quality(Q, Names)) for a quality not on Scale.
%   @error qgolog(not_paper_scale(Name, Why)) for a scale unfit for the
%          paper model.
%   @error qgolog(optimal_limit(Stage, N, Max)) when the scenario's N
%          columns are more than the Max that the words solver (Stage =
%          `words`, 64) or the exact search (`search`, 8) takes on and
%          no linear method (monotone, absorbing, relay, types,
%          destroying) proves a plan.

optimal_plan(Scale, Observed, Goal, Plan, Reached) :-
    optimal_plan(Scale, Observed, Goal, Plan, Reached, _).

%!  optimal_plan(+Scale, +Observed, +Goal, -Plan, -Reached, -Method) is det.
%
%   As optimal_plan/5; Method is `monotone`, `absorbing`, `relay`,
%   `types`, `destroying`, `words`, `search` or `stuck` (see the module
%   comment).

optimal_plan(Scale, Observed, Goal, Plan, Reached, Method) :-
    check_input(Scale, Observed, Goal),
    optimal_plan_(Scale, Observed, Goal, Plan0, Reached0, Method0),
    Plan = Plan0,
    Reached = Reached0,
    Method = Method0.

check_input(Scale, Observed, Goal) :-
    scenario_columns_check(Scale, Observed, Goal),
    scale_granularity(Scale, _).

%!  scenario_columns_check(+Scale, +Observed:list, +Goal:list) is det.
%
%   Observed and Goal are lists of qualities of Scale, one per column.
%
%   @error qgolog(column_count_mismatch(NObserved, NGoal)) if the lists
%   differ in length; qgolog(unknown_quality(Q, Names)) for a quality
%   not on Scale; a type error if they are not lists of atoms.

scenario_columns_check(Scale, Observed, Goal) :-
    must_be(dict, Scale),
    must_be(list(atom), Observed),
    must_be(list(atom), Goal),
    length(Observed, NO),
    length(Goal, NG),
    (   NO =:= NG
    ->  true
    ;   throw(error(qgolog(column_count_mismatch(NO, NG)), _))
    ),
    scale_quality_names(Scale, Names),
    append(Observed, Goal, All),
    sort(All, Used),
    forall(member(Q, Used),
           (   memberchk(Q, Names)
           ->  true
           ;   throw(error(qgolog(unknown_quality(Q, Names)), _))
           )).

prolog:message(error(qgolog(column_count_mismatch(NO, NG)), _)) -->
    [ 'The goal names ~w columns but ~w were observed; they must match.'-
      [NG, NO] ].

optimal_plan_(Scale, Observed, Goal, Plan, Reached, Method) :-
    column_profiles(Scale, Observed, Goal, Codes, Table, Used, Counts),
    aggregate_profiles(Counts, Sums),
    Sums = sums(SumLo, SumHi, AnySink, AllTyped),
    length(Codes, N),
    (   AllTyped == true, SumLo =< 0, ( SumHi >= 0 ; AnySink == true )
    ->  monotone_plan(Codes, Table, Counts, Plan),
        Reached = true, Method = monotone
    ;   AllTyped == true, SumLo =< 0,
        absorbing_plan(Codes, Table, Counts, Plan)
    ->  Reached = true, Method = absorbing
    ;   \+ ( member(Code, Used),
             arg(Code, Table, B0-_),
             take_possible(Scale, B0) )
    ->  Plan = [], Reached = false, Method = stuck
    ;   per_column_first(N)
    ->  (   words_plan(Scale, Observed, Goal, Plan0, Key)
        ->  Plan = Plan0, Method = words,
            key_reached(Key, Reached)
        ;   reduced_search(Scale, Observed, Goal, Plan, Reached),
            Method = search
        )
    ;   relay_plan(Scale, Observed, Goal, Plan0, Key)
    ->  Plan = Plan0, Method = relay,
        key_reached(Key, Reached)
    ;   column_types_of_codes(Scale, Codes, Types),
        (   types_plan_of_types(Scale, Types, Plan0, Key)
        ->  Method0 = types
        ;   destroy_plan_of_types(Scale, Observed, Goal, Types, Plan0, Key)
        ->  Method0 = destroying
        )
    ->  Plan = Plan0, Method = Method0,
        key_reached(Key, Reached)
    ;   words_column_limit(MaxWords),
        N > MaxWords
    ->  throw(error(qgolog(optimal_limit(words, N, MaxWords)), _))
    ;   words_plan(Scale, Observed, Goal, Plan0, Key)
    ->  Plan = Plan0, Method = words,
        key_reached(Key, Reached)
    ;   search_column_limit(MaxSearch),
        throw(error(qgolog(optimal_limit(search, N, MaxSearch)), _))
    ).

key_reached(k(F, _, _), Reached) :-
    (   F =:= 0
    ->  Reached = true
    ;   Reached = false
    ).

%   Up to this many columns the per-column methods (words, then exact
%   search) answer, as they did before the type-level method existed:
%   the plans of small scenarios (the experiments' multisets, whose
%   figures docs/EXPERIMENTS.md reports to the last digit) stay the same.
per_column_first(N) :-
    search_column_limit(Max),
    N =< Max.

%   The sizes the per-column methods take on.  Monotone, absorbing and
%   the type-level plans are linear in the columns and have no limit.  The
%   words solver grows quadratically with the columns (40 columns about
%   1 s, 100 about 10 s); the exact search, when no plan of words meets
%   the lower bound, exponentially (5 columns up to seconds).
words_column_limit(64).
search_column_limit(8).

prolog:message(error(qgolog(optimal_limit(words, N, Max)), _)) -->
    [ 'The optimal planner proves a plan optimal at any size when a plan of one-turn words, with at most one column destroying blocks at the top, meets its lower bound; this goal needs more, which its per-column proof handles for at most ~D columns, and this scenario has ~D: that proof grows quadratically with the columns.'-
      [Max, N] ].
prolog:message(error(qgolog(optimal_limit(search, N, Max)), _)) -->
    [ 'The optimal planner needs its exact search of the joint beliefs here, which it does for at most ~D columns, and this scenario has ~D: that search grows exponentially with the columns.'-
      [Max, N] ].

%!  closeness_lower_bound(+Scale, +Observed, +Goal, -Bound) is det.
%
%   Bound is `Failing-Distance`, a lower bound (in standard order) on
%   the closeness of every situation reachable from the observed
%   qualities: the number of columns whose goal test fails, then the sum
%   of distances between main belief and goal (the closeness part of
%   qgolog_blocks_plan_bound:plan_lower_bound/4).

closeness_lower_bound(Scale, Observed, Goal, F-D) :-
    plan_lower_bound(Scale, Observed, Goal, k(F, D, _)).
