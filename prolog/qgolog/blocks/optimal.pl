:- module(qgolog_blocks_optimal,
          [ optimal_plan/5,             % +Scale, +Observed, +Goal, -Plan, -Reached
            optimal_plan/6,             % +Scale, +Observed, +Goal, -Plan, -Reached, -Method
            closeness_lower_bound/4,    % +Scale, +Observed, +Goal, -Bound
            scenario_columns_check/3    % +Scale, +Observed, +Goal
          ]).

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

%   ---------------------------------------------------------------
%   Column profiles, computed with the model once per type
%   ---------------------------------------------------------------

%   Codes: the type code of every column (column_codes/4 of
%   qgolog_blocks_optimal_types); Table: a term whose argument Code is
%   Belief0-Profile for every code in Used (the codes in use, in
%   order); Counts: each distinct profile with its number of columns
%   (columns of one type add the same totals).  The columns are counted
%   in one pass over the codes, and no term per column is made: the
%   plans below walk the codes and look their profile up in Table.
column_profiles(Scale, Observed, Goal, Codes, Table, Used, Counts) :-
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    column_codes(Scale, Observed, Goal, Codes),
    NT is NQ * NQ,
    code_counts(Codes, NT, CodeCounts),
    pairs_keys(CodeCounts, Used),
    functor(Table, types, NT),
    NameTerm =.. [names|Names],
    maplist(code_profile(Scale, NQ, NameTerm, Table), CodeCounts, ProfCounts0),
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

%   Every column starts from its change closest to 0 (initial_change/2);
%   the takes (or puts) still missing go to the first columns with room,
%   in column order: more takes for the givers (FPlus >= FMinus), else
%   more puts, none absorbed, then the rest on the first Sink.  One pass
%   over the codes computes each column's change and writes its run of
%   takes or puts; Left, the puts a Sink absorbs, is known from the
%   counts beforehand.
monotone_plan(Codes, Table, Counts, Plan) :-
    foldl(add_initial, Counts, 0-0-0, FPlus-FMinus-Room),
    (   FPlus >= FMinus
    ->  Extra is FPlus - FMinus,
        lower_runs(Codes, 1, Table, Extra, Takes, Puts)
    ;   Extra is FMinus - FPlus,
        Left is max(0, Extra - Room),
        raise_runs(Codes, 1, Table, Extra, Left, Takes, Puts)
    ),
    runs_moves(Takes, Puts, Plan, []).

%   FPlus, FMinus: the puts and takes of the initial changes; Room: the
%   puts the columns with a change >= 0 can still take, none absorbed.
add_initial(Prof-N, P0-M0-R0, P-M-R) :-
    Prof = prof(_, Hi, _, _, _, _, _),
    initial_change(Prof, D),
    P is P0 + N * max(D, 0),
    M is M0 + N * max(-D, 0),
    (   D >= 0
    ->  R is R0 + N * (Hi - D)
    ;   R = R0
    ).

initial_change(prof(Lo, Hi, _, _, _, _, _), D) :-
    D is max(Lo, min(Hi, 0)).

lower_runs([], _, _, W, [], []) :-
    W =:= 0.
lower_runs([C|Cs], I, Table, W0, Takes, Puts) :-
    arg(C, Table, _-Prof),
    Prof = prof(Lo, _, _, _, _, _, _),
    initial_change(Prof, D0),
    (   D0 =< 0
    ->  Step is min(W0, D0 - Lo)
    ;   Step = 0
    ),
    D is D0 - Step,
    W is W0 - Step,
    change_run(D, I, Takes, Takes1, Puts, Puts1),
    I1 is I + 1,
    lower_runs(Cs, I1, Table, W, Takes1, Puts1).

raise_runs([], _, _, _, W2, [], []) :-
    W2 =:= 0.
raise_runs([C|Cs], I, Table, W10, W20, Takes, Puts) :-
    arg(C, Table, _-Prof),
    Prof = prof(_, Hi, _, _, Sink, _, _),
    initial_change(Prof, D0),
    (   D0 >= 0
    ->  Step is min(W10, Hi - D0)
    ;   Step = 0
    ),
    D1 is D0 + Step,
    W1 is W10 - Step,
    (   Sink == true, D1 >= 0
    ->  D is D1 + W20, W2 = 0
    ;   D = D1, W2 = W20
    ),
    change_run(D, I, Takes, Takes1, Puts, Puts1),
    I1 is I + 1,
    raise_runs(Cs, I1, Table, W1, W2, Takes1, Puts1).

%   A change D < 0 is a run I-(-D) of takes, D > 0 a run I-D of puts.
change_run(D, I, T0, T, P0, P) :-
    (   D < 0
    ->  N is -D, T0 = [I-N|T], P0 = P
    ;   D > 0
    ->  P0 = [I-D|P], T0 = T
    ;   T0 = T, P0 = P
    ).

%   ---------------------------------------------------------------
%   3. One absorbing column
%   ---------------------------------------------------------------

absorbing_plan(Codes, Table, Counts, Plan) :-
    \+ memberchk(none-_, Counts),
    foldl(add_totals, Counts, t(0,0,0,0,0), Totals),
    findall(L-cand(Prof, R, M),
            ( member(Prof-_, Counts),
              Prof = prof(_, _, _, R, _, MMin, MMax),
              MMin \== none,
              others_totals(Totals, Prof, Others),
              between(MMin, MMax, M),
              absorbing_cost(Others, R, M, L)
            ),
            Cands0),
    keysort(Cands0, Cands),
    member(_-cand(XProf, R, M), Cands),
    first_index(Codes, 1, Table, XProf, X),
    absorbing_construct(Codes, Table, Counts, X, XProf, R, M, Plan),
    !.

%   The first column whose profile is Prof.
first_index([C|Cs], I, Table, Prof, X) :-
    arg(C, Table, _-P),
    (   P == Prof
    ->  X = I
    ;   I1 is I + 1,
        first_index(Cs, I1, Table, Prof, X)
    ).

%   The counts without one column of profile Prof.
counts_without(Counts0, Prof, Counts) :-
    selectchk(Prof-N, Counts0, Rest),
    (   N =:= 1
    ->  Counts = Rest
    ;   N1 is N - 1,
        Counts = [Prof-N1|Rest]
    ).

%   Totals: the sums over all columns of t(F+, F-, Up room, Down room,
%   Caps).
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

%   Build the plan for absorbing column X (raised by R, gives M).  The
%   other columns' changes start from initial_change/2 and are adjusted
%   in four steps, each giving what it still has to the first columns
%   with room, in column order: (A) P - FP more puts on the columns that
%   cannot give, (B) the rest of them on any column, (C) G - FM more
%   takes, (D) E blocks lent.  One pass over the codes does the four
%   steps on each column (each step's amount at the start of the pass is
%   known from the counts) and writes its runs of takes and puts.
absorbing_construct(Codes, Table, Counts, X, XProf, R, M, Plan) :-
    counts_without(Counts, XProf, OtherCounts),
    foldl(add_others, OtherCounts, s(0, 0, 0, 0), s(FP, FM, U, RoomA)),
    P is max(FP, min(M, FP + U)),
    W1 is P - FP,
    W2 is W1 - min(W1, RoomA),
    G is max(FM, P - M + R),
    W3 is G - FM,
    E is max(0, M - P),
    loan_runs(Codes, 1, X, Table, w(W1, W2, W3, E), Takes, Puts, 0-0, NT-NP),
    O is NP - M,
    K is NT - O,
    O >= 0,
    K >= R,
    split_runs(K, Takes, ToX, Paired),
    split_runs(O, Puts, PairedPuts, FromX),
    foldl(moves_to(X), ToX, Plan, Plan1),
    runs_moves(Paired, PairedPuts, Plan1, Plan2),
    foldl(moves_from(X), FromX, Plan2, []).

%   The others' initial puts FP and takes FM, their up room U and the
%   room RoomA of step (A).
add_others(Prof-N, s(FP0, FM0, U0, A0), s(FP, FM, U, A)) :-
    Prof = prof(Lo, Hi, _, _, _, _, _),
    initial_change(Prof, D0),
    profile_totals(Prof, t(_, _, U1, _, _)),
    FP is FP0 + N * max(D0, 0),
    FM is FM0 + N * max(-D0, 0),
    U is U0 + N * U1,
    (   D0 >= 0, Lo >= 0
    ->  A is A0 + N * (Hi - D0)
    ;   A = A0
    ).

loan_runs([], _, _, _, w(_, W2, W3, E), [], [], NTP, NTP) :-
    W2 =:= 0,
    W3 =:= 0,
    E =:= 0.
loan_runs([C|Cs], I, X, Table, W0, Takes, Puts, NT0-NP0, NTP) :-
    I1 is I + 1,
    (   I =:= X
    ->  loan_runs(Cs, I1, X, Table, W0, Takes, Puts, NT0-NP0, NTP)
    ;   W0 == w(0, 0, 0, 0)
    ->  % nothing left to adjust: the initial change
        arg(C, Table, _-Prof),
        initial_change(Prof, D),
        change_run(D, I, Takes, Takes1, Puts, Puts1),
        NT1 is NT0 + max(0, -D),
        NP1 is NP0 + max(0, D),
        loan_runs(Cs, I1, X, Table, W0, Takes1, Puts1, NT1-NP1, NTP)
    ;   arg(C, Table, _-Prof),
        Prof = prof(Lo, Hi, Cap, _, _, _, _),
        W0 = w(W10, W20, W30, E0),
        initial_change(Prof, D0),
        (   D0 >= 0, Lo >= 0
        ->  S1 is min(W10, Hi - D0)
        ;   S1 = 0
        ),
        D1 is D0 + S1,
        (   D1 >= 0
        ->  S2 is min(W20, Hi - D1)
        ;   S2 = 0
        ),
        D2 is D1 + S2,
        (   D2 =< 0
        ->  S3 is min(W30, D2 - Lo)
        ;   S3 = 0
        ),
        D is D2 - S3,
        Lend is min(E0, Cap - max(0, -D)),
        W11 is W10 - S1, W21 is W20 - S2, W31 is W30 - S3, E1 is E0 - Lend,
        NTI is max(0, -D) + Lend,
        NPI is max(0, D) + Lend,
        repeat_index(NTI, I, Takes, Takes1),
        repeat_index(NPI, I, Puts, Puts1),
        NT1 is NT0 + NTI,
        NP1 is NP0 + NPI,
        loan_runs(Cs, I1, X, Table, w(W11, W21, W31, E1), Takes1, Puts1,
                  NT1-NP1, NTP)
    ).

repeat_index(N, I, L0, L) :-
    (   N =:= 0
    ->  L0 = L
    ;   L0 = [I-N|L]
    ).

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
    move_run(N, move(I, X), Moves0, Moves).

moves_from(X, J-N, Moves0, Moves) :-
    move_run(N, move(X, J), Moves0, Moves).

%!  closeness_lower_bound(+Scale, +Observed, +Goal, -Bound) is det.
%
%   Bound is `Failing-Distance`, a lower bound (in standard order) on
%   the closeness of every situation reachable from the observed
%   qualities: the number of columns whose goal test fails, then the sum
%   of distances between main belief and goal (the closeness part of
%   qgolog_blocks_plan_bound:plan_lower_bound/4).

closeness_lower_bound(Scale, Observed, Goal, F-D) :-
    plan_lower_bound(Scale, Observed, Goal, k(F, D, _)).
