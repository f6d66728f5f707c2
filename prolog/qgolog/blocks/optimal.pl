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

**6. Per-column methods, for small scenarios.**  When no type-level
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
types, destroying, words, search or stuck.

**Sizes.**  Shapes 1, 3 and the type-level methods take time and memory
linear in the columns (bench/bench_optimal.pl, docs/PLANNERS.md).  The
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
:- use_module(library(qgolog/blocks/optimal_destroy)).
:- use_module(library(qgolog/blocks/optimal_search)).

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
%          no linear method (monotone, absorbing, types, destroying)
%          proves a plan.

optimal_plan(Scale, Observed, Goal, Plan, Reached) :-
    optimal_plan(Scale, Observed, Goal, Plan, Reached, _).

%!  optimal_plan(+Scale, +Observed, +Goal, -Plan, -Reached, -Method) is det.
%
%   As optimal_plan/5; Method is `monotone`, `absorbing`, `types`,
%   `destroying`, `words`, `search` or `stuck` (see the module comment).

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
    column_profiles(Scale, Observed, Goal, Codes, Cols, Counts),
    aggregate_profiles(Counts, Sums),
    Sums = sums(SumLo, SumHi, AnySink, AllTyped),
    (   AllTyped == true, SumLo =< 0, ( SumHi >= 0 ; AnySink == true )
    ->  monotone_plan(Cols, Plan),
        Reached = true, Method = monotone
    ;   AllTyped == true, SumLo =< 0,
        absorbing_plan(Cols, Counts, Plan)
    ->  Reached = true, Method = absorbing
    ;   \+ ( member(c(_, _, B0, _), Cols), take_possible(Scale, B0) )
    ->  Plan = [], Reached = false, Method = stuck
    ;   length(Cols, N),
        per_column_first(N)
    ->  (   words_plan(Scale, Observed, Goal, Plan0, Key)
        ->  Plan = Plan0, Method = words,
            key_reached(Key, Reached)
        ;   reduced_search(Scale, Observed, Goal, Plan, Reached),
            Method = search
        )
    ;   column_types_of_codes(Scale, Codes, Types),
        (   types_plan_of_types(Scale, Types, Plan0, Key)
        ->  Method0 = types
        ;   destroy_plan_of_types(Scale, Observed, Goal, Types, Plan0, Key)
        ->  Method0 = destroying
        )
    ->  Plan = Plan0, Method = Method0,
        key_reached(Key, Reached)
    ;   length(Cols, N),
        words_column_limit(MaxWords),
        N > MaxWords
    ->  throw(error(qgolog(optimal_limit(words, N, MaxWords)), _))
    ;   words_plan(Scale, Observed, Goal, Plan0, Key)
    ->  Plan = Plan0, Method = words,
        key_reached(Key, Reached)
    ;   length(Cols, N),
        search_column_limit(MaxSearch),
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

%   ---------------------------------------------------------------
%   Column profiles, computed with the model once per type
%   ---------------------------------------------------------------

%   Cols: list of c(Index, Goal, Belief0, Profile); Counts: each
%   distinct profile with its number of columns (columns of one type add
%   the same totals), from the counts of the types.  A type is coded as
%   an integer (column_codes/4 of qgolog_blocks_optimal_types), so that
%   counting the types sorts integers.
column_profiles(Scale, Observed, Goal, Codes, Cols, Counts) :-
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    column_codes(Scale, Observed, Goal, Codes),
    msort(Codes, Sorted),
    clumped(Sorted, CodeCounts),
    NT is NQ * NQ,
    functor(Table, types, NT),
    NameTerm =.. [names|Names],
    maplist(code_profile(Scale, NQ, NameTerm, Table), CodeCounts, ProfCounts0),
    foldl(column_profile(Table), Codes, Goal, Cols, 1, _),
    msort(ProfCounts0, ProfCounts1),
    group_pairs_by_key(ProfCounts1, Grouped),
    maplist(sum_group, Grouped, Counts).

code_profile(Scale, NQ, NameTerm, Table, Code-N, Prof-N) :-
    IQ is (Code - 1) // NQ + 1,
    IG is (Code - 1) mod NQ + 1,
    arg(IQ, NameTerm, Q),
    arg(IG, NameTerm, G),
    type_profile(Scale, Q-G, B0-Prof),
    arg(Code, Table, B0-Prof).

column_profile(Table, Code, G, c(I, G, B0, Prof), I, I1) :-
    arg(Code, Table, B0-Prof),
    I1 is I + 1.

sum_group(Prof-Ns, Prof-N) :-
    sum_list(Ns, N).

%   prof(Lo, Hi, Cap, Up, Sink, MMin, MMax) or none (goal not reachable
%   by a monotone word).  MMin/MMax are `none` when the goal cannot be
%   reached by takes from the top.
type_profile(Scale, Q-G, B0-Prof) :-
    observed_belief(Scale, Q, B0),
    take_chain(Scale, B0, Down),
    put_chain(Scale, B0, UpBs, Top),
    length(Down, Cap),
    length(UpBs, Up),
    reverse(Down, DownRev),
    append(DownRev, [B0|UpBs], Line),
    Start is -Cap,
    findall(D, ( nth0(K, Line, B), goal_holds(Scale, B, G), D is Start + K ),
            Ds),
    (   Ds = [Lo|_]
    ->  last(Ds, Hi),
        (   goal_holds(Scale, Top, G)
        ->  Sink = true
        ;   Sink = false
        ),
        take_chain(Scale, Top, FromTop),
        findall(M, ( nth1(M, FromTop, B), goal_holds(Scale, B, G) ), Ms),
        (   Ms = [MMin|_]
        ->  last(Ms, MMax)
        ;   MMin = none, MMax = none
        ),
        Prof = prof(Lo, Hi, Cap, Up, Sink, MMin, MMax)
    ;   Prof = none
    ).

%   The beliefs after 1, 2, ... takes, while takes are possible.
take_chain(Scale, B0, Bs) :-
    (   take_possible(Scale, B0)
    ->  belief_after_take(Scale, B0, B1),
        Bs = [B1|Bs1],
        take_chain(Scale, B1, Bs1)
    ;   Bs = []
    ).

%   The beliefs after 1, 2, ... puts until the top absorbs; Top the last.
put_chain(Scale, B0, Bs, Top) :-
    belief_after_put(Scale, B0, B1),
    (   B1 == B0
    ->  Bs = [], Top = B0
    ;   Bs = [B1|Bs1],
        put_chain(Scale, B1, Bs1, Top)
    ).

%   The sums over all columns, from each profile's count.
aggregate_profiles(Counts, sums(SumLo, SumHi, AnySink, AllTyped)) :-
    foldl(add_profile, Counts, s(0, 0, false, true),
          s(SumLo, SumHi, AnySink, AllTyped)).

add_profile(Prof-N, S0, S) :-
    add_profile_(Prof, N, S0, S).

add_profile_(none, _, s(L, H, S, _), s(L, H, S, false)).
add_profile_(prof(Lo, Hi, _, _, Sink, _, _), N, s(L0, H0, S0, T),
             s(L, H, S, T)) :-
    L is L0 + N * Lo,
    H is H0 + N * Hi,
    (   Sink == true
    ->  S = true
    ;   S = S0
    ).

%   ---------------------------------------------------------------
%   1. Monotone plans
%   ---------------------------------------------------------------

monotone_plan(Cols, Plan) :-
    maplist(initial_change, Cols, D0s),
    sum_changes(D0s, FPlus, FMinus),
    (   FPlus >= FMinus
    ->  Extra is FPlus - FMinus,
        foldl(lower_change, Cols, D0s, Ds, Extra, 0)
    ;   Extra is FMinus - FPlus,
        foldl(raise_change(any), Cols, D0s, Ds1, Extra, Left),
        foldl(absorb_change, Cols, Ds1, Ds, Left, 0)
    ),
    changes_lists(Cols, Ds, Takes, Puts),
    runs_moves(Takes, Puts, Plan, []).

initial_change(c(_, _, _, prof(Lo, Hi, _, _, _, _, _)), D) :-
    D is max(Lo, min(Hi, 0)).

sum_changes(Ds, Plus, Minus) :-
    foldl(add_change, Ds, 0-0, Plus-Minus).

add_change(D, P0-M0, P-M) :-
    P is P0 + max(D, 0),
    M is M0 + max(-D, 0).

%   Lower a change (more takes) by up to the amount still wanted.
lower_change(c(_, _, _, prof(Lo, _, _, _, _, _, _)), D0, D, W0, W) :-
    (   D0 =< 0
    ->  Step is min(W0, D0 - Lo)
    ;   Step = 0
    ),
    D is D0 - Step,
    W is W0 - Step.

%   Raise a change (more puts, none absorbed) by up to the amount wanted.
%   Which = any, or nonneg (only columns that cannot give).
raise_change(Which, c(_, _, _, prof(Lo, Hi, _, _, _, _, _)), D0, D, W0, W) :-
    (   D0 >= 0, ( Which == any ; Lo >= 0 )
    ->  Step is min(W0, Hi - D0)
    ;   Step = 0
    ),
    D is D0 + Step,
    W is W0 - Step.

%   A Sink takes all that is left: puts beyond Up are absorbed.
absorb_change(c(_, _, _, prof(_, _, _, _, Sink, _, _)), D0, D, W0, W) :-
    (   Sink == true, D0 >= 0
    ->  D is D0 + W0, W = 0
    ;   D = D0, W = W0
    ).

%   Takes and Puts: runs Column-Count of takes / puts, in column order.
changes_lists(Cols, Ds, Takes, Puts) :-
    foldl(change_letters, Cols, Ds, Takes-Puts, []-[]).

change_letters(c(I, _, _, _), D, T0-P0, T-P) :-
    (   D < 0
    ->  N is -D, repeat_index(N, I, T0, T), P0 = P
    ;   repeat_index(D, I, P0, P), T0 = T
    ).

repeat_index(N, I, L0, L) :-
    (   N =:= 0
    ->  L0 = L
    ;   L0 = [I-N|L]
    ).

run_letters(Runs, N) :-
    foldl(add_run, Runs, 0, N).

add_run(_-K, N0, N) :-
    N is N0 + K.

%   ---------------------------------------------------------------
%   3. One absorbing column
%   ---------------------------------------------------------------

absorbing_plan(Cols, Counts, Plan) :-
    \+ memberchk(none-_, Counts),
    type_totals(Cols, Counts, Types, Totals),
    findall(L-cand(X, R, M),
            ( member(Prof-X, Types),
              Prof = prof(_, _, _, R, _, MMin, MMax),
              MMin \== none,
              others_totals(Totals, Prof, Others),
              between(MMin, MMax, M),
              absorbing_cost(Others, R, M, L)
            ),
            Cands0),
    keysort(Cands0, Cands),
    member(_-cand(X, R, M), Cands),
    absorbing_construct(Cols, Counts, X, R, M, Plan),
    !.

%   Types: Prof-FirstIndex for every distinct profile; Totals the sums
%   over all columns of t(F+, F-, Up room, Down room, Caps).
type_totals(Cols, Counts, Types, Totals) :-
    findall(Prof-I, ( member(Prof-_, Counts),
                      first_index(Cols, Prof, I) ),
            Types),
    foldl(add_totals, Counts, t(0,0,0,0,0), Totals).

first_index([c(I, _, _, P)|Cs], Prof, First) :-
    (   P == Prof
    ->  First = I
    ;   first_index(Cs, Prof, First)
    ).

%   The counts without one column of profile Prof.
counts_without(Counts0, Prof, Counts) :-
    selectchk(Prof-N, Counts0, Rest),
    (   N =:= 1
    ->  Counts = Rest
    ;   N1 is N - 1,
        Counts = [Prof-N1|Rest]
    ).

add_totals(Prof-N, T0, T) :-
    profile_totals(Prof, t(A,B,C,D,E)),
    A1 is N*A, B1 is N*B, C1 is N*C, D1 is N*D, E1 is N*E,
    totals_plus(T0, t(A1,B1,C1,D1,E1), T).

profile_totals(prof(Lo, Hi, Cap, _, _, _, _), t(FP, FM, U, V, Cap)) :-
    FP is max(Lo, 0),
    FM is max(-Hi, 0),
    U is max(0, Hi - max(Lo, 0)),
    V is max(0, -Lo) - max(0, -Hi).

totals_plus(t(A,B,C,D,E), t(A1,B1,C1,D1,E1), t(A2,B2,C2,D2,E2)) :-
    A2 is A+A1, B2 is B+B1, C2 is C+C1, D2 is D+D1, E2 is E+E1.

others_totals(t(A,B,C,D,E), Prof, t(A2,B2,C2,D2,E2)) :-
    profile_totals(Prof, t(A1,B1,C1,D1,E1)),
    A2 is A-A1, B2 is B-B1, C2 is C-C1, D2 is D-D1, E2 is E-E1.

absorbing_cost(t(FP, FM, U, V, C), R, M, L) :-
    P is max(FP, min(M, FP + U)),
    G is max(FM, P - M + R),
    G =< FM + V,
    E is max(0, M - P),
    G + E =< C,
    L is G + E + M.

%   Build the plan for absorbing column X (raised by R, gives M).
absorbing_construct(Cols, Counts, X, R, M, Plan) :-
    exclude(column_index(X), Cols, Others),
    maplist(initial_change, Others, D0s),
    sum_changes(D0s, FP, FM),
    nth1(X, Cols, c(X, _, _, XProf)),
    counts_without(Counts, XProf, OtherCounts),
    foldl(profile_up_room, OtherCounts, 0, U),
    P is max(FP, min(M, FP + U)),
    W1 is P - FP,
    foldl(raise_change(nonneg), Others, D0s, D1s, W1, W2),
    foldl(raise_change(any), Others, D1s, D2s, W2, 0),
    G is max(FM, P - M + R),
    W3 is G - FM,
    foldl(lower_change, Others, D2s, Ds, W3, 0),
    E is max(0, M - P),
    foldl(lend, Others, Ds, Es, E, 0),
    loan_lists(Others, Ds, Es, Takes, Puts),
    run_letters(Takes, NT),
    run_letters(Puts, NP),
    O is NP - M,
    K is NT - O,
    O >= 0,
    K >= R,
    split_runs(K, Takes, ToX, Paired),
    split_runs(O, Puts, PairedPuts, FromX),
    foldl(moves_to(X), ToX, Plan, Plan1),
    runs_moves(Paired, PairedPuts, Plan1, Plan2),
    foldl(moves_from(X), FromX, Plan2, []).

%   The first K takes go to X (phase 1), the other takes pair with the
%   first puts (there are O of each), and X gives the remaining puts
%   (phase 2).  split_runs(+K, +Runs, -Front, -Back): the first K
%   letters of Runs, and the others.
split_runs(K, Runs, Front, Back) :-
    (   K =:= 0
    ->  Front = [], Back = Runs
    ;   Runs = [I-N|Runs1],
        (   N =< K
        ->  Front = [I-N|Front1],
            K1 is K - N,
            split_runs(K1, Runs1, Front1, Back)
        ;   Front = [I-K],
            N1 is N - K,
            Back = [I-N1|Runs1]
        )
    ).

moves_to(X, I-N, Moves0, Moves) :-
    repeat_move(N, I, X, Moves0, Moves).

moves_from(X, J-N, Moves0, Moves) :-
    repeat_move(N, X, J, Moves0, Moves).

repeat_move(N, X, Y, Moves0, Moves) :-
    repeated_move(N, move(X, Y), Moves0, Moves).

%   N times the same move term (one term for the run).
repeated_move(N, Move, Moves0, Moves) :-
    (   N =:= 0
    ->  Moves0 = Moves
    ;   Moves0 = [Move|Moves1],
        N1 is N - 1,
        repeated_move(N1, Move, Moves1, Moves)
    ).

column_index(X, c(I, _, _, _)) :-
    I =:= X.

profile_up_room(Prof-N, U0, U) :-
    profile_totals(Prof, t(_, _, U1, _, _)),
    U is U0 + N * U1.

lend(c(_, _, _, prof(_, _, Cap, _, _, _, _)), D, L, W0, W) :-
    L is min(W0, Cap - max(0, -D)),
    W is W0 - L.

loan_lists(Others, Ds, Es, Takes, Puts) :-
    foldl(loan_letters, Others, Ds, Es, Takes-Puts, []-[]).

loan_letters(c(I, _, _, _), D, E, T0-P0, T-P) :-
    NT is max(0, -D) + E,
    NP is max(0, D) + E,
    repeat_index(NT, I, T0, T),
    repeat_index(NP, I, P0, P).

%!  closeness_lower_bound(+Scale, +Observed, +Goal, -Bound) is det.
%
%   Bound is `Failing-Distance`, a lower bound (in standard order) on
%   the closeness of every situation reachable from the observed
%   qualities: the number of columns whose goal test fails, then the sum
%   of distances between main belief and goal (the closeness part of
%   qgolog_blocks_plan_bound:plan_lower_bound/4).

closeness_lower_bound(Scale, Observed, Goal, F-D) :-
    plan_lower_bound(Scale, Observed, Goal, k(F, D, _)).
