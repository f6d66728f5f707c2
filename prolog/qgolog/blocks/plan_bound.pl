:- module(qgolog_blocks_plan_bound,
          [ plan_lower_bound/4,         % +Scale, +Observed, +Goal, -Key
            table_lower_bound/5,        % +Table, +Goal, +Beliefs0, -Key, -Relaxed
            coupled_bound/2,            % +Relaxed, -Key
            belief_distances/5          % +Trans, +Belief0, +TakeCost, +PutCost, -Dist
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> A lower bound on every plan's closeness and length (paper model)

The closest situation of a moving-blocks scenario (most columns whose
goal test holds, then the smallest sum of distances between main belief
and goal, then the fewest moves) is bounded from below, for every plan,
by reasoning per column and over a few sums.  Whatever the plan, each
column ends in a belief its own automaton reaches, and:

  - the sum of positions never grows (the K absorbed puts make up the
    difference), and when it shrinks at all, the end has at least the
    blocks of one column at the top and of every other column at its
    lowest (the situation right after the last absorbed put);
  - a plan of L moves has L >= the sum of the columns' takes,
    L >= the sum of their non-absorbed puts plus K, and L >= every
    column's word length;
  - when blocks are destroyed, L >= K + the letters of the last
    absorbing column's word without its absorbed puts (it must go up to
    the top before, with puts other than the K, and come down to its
    end after).

Minimising the closeness, then each of these measures of L, over the
columns' ends (a knapsack over the sum of position changes) gives the
lower bound k(F, D, L) of plan_lower_bound/4.  coupled_bound/2 is a
second, slower knapsack whose cells also fix the sum of takes, which
couples the measures.  qgolog_blocks_words looks for plans that meet these
bounds (so its plans are proven optimal); qgolog_blocks_optimal's search stops
at the closeness part.  The tests check the bound against brute force
on random cases on many scales.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(aggregate)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).

%!  plan_lower_bound(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                   -Key) is det.
%
%   Key = k(Failing, Distance, Moves) is a lower bound, in standard
%   order, on the closeness and length of every plan's end.

plan_lower_bound(Scale, Observed, Goal, Key) :-
    maplist(observed_belief(Scale), Observed, Bs0),
    belief_table(Scale, Goal, Bs0, Table),
    table_lower_bound(Table, Goal, Bs0, Key, _).

%!  table_lower_bound(+Table, +Goal:list(atom), +Beliefs0:list,
%!                    -Key, -Relaxed) is det.
%
%   As plan_lower_bound/4, from the columns' belief table
%   (qgolog_blocks_belief_table) and initial beliefs; Relaxed keeps what
%   coupled_bound/2 needs.

table_lower_bound(table(Trans, Close), Goal, Bs0, k(F, D, L),
                  relaxed(Metrics, Least)) :-
    assoc_to_keys(Trans, Beliefs),
    aggregate_all(max(P), member(pb(P, _), Beliefs), Top),
    memberchk(pb(Top, TopMain), Beliefs),
    shortest(Trans, pb(Top, TopMain), 1, 1, FromTop),
    pairs_keys_values(Types, Goal, Bs0),
    sort(Types, Distinct),
    maplist(type_metrics(Trans, Close, Top-FromTop), Distinct, TypeMetrics),
    list_to_assoc(TypeMetrics, MetricsOf),
    maplist(type_lookup(MetricsOf), Types, Metrics),
    absorbing_floor(Top, Bs0, Metrics, Least),
    relaxed_best(Metrics, Least, k(F, D, L)).

%   absorbing_floor(+Top, +Beliefs0, +Metrics, -Least): when a plan
%   destroys blocks at all, the sum of position changes is at least
%   Least.  Right after the last absorbed put its column is at the top
%   and every other column at a position it can reach; no block is
%   destroyed after that, so the final sum of positions is at least
%   Top + (sum of the others' lowest reachable positions).
absorbing_floor(Top, Bs0, Metrics, Least) :-
    maplist(lowest_position, Bs0, Metrics, Lowest),
    sum_list(Lowest, SumLowest),
    max_list(Lowest, MaxLowest),
    foldl(add_position, Bs0, 0, Sum0),
    Least is Top + SumLowest - MaxLowest - Sum0.

lowest_position(pb(P0, _), Ms, Lowest) :-
    aggregate_all(min(Dl), member(m(_, _, Dl, _, _, _, _), Ms), MinDl),
    Lowest is P0 + MinDl.

add_position(pb(P, _), S0, S) :-
    S is S0 + P.

%   Columns of one type (goal and belief) have the same metrics.
type_metrics(Trans, Close, TopFrom, G-B0, (G-B0)-Metrics) :-
    column_metrics(Trans, Close, TopFrom, G, B0, Metrics).

type_lookup(MetricsOf, Type, Metrics) :-
    get_assoc(Type, MetricsOf, Metrics).

%   m(F, D, Change, MinTakes, MinPuts, MinLength, ViaTop) for every
%   belief the column can reach: its closeness, its change of position,
%   the fewest takes, puts and letters of a word that ends there, and
%   the fewest non-absorbed letters of a word that visits the top on the
%   way there (a large number when the top cannot come back to it).
column_metrics(Trans, Close, Top-FromTop, G, B0, Metrics) :-
    shortest(Trans, B0, 1, 0, ByTakes),
    shortest(Trans, B0, 0, 1, ByPuts),
    shortest(Trans, B0, 1, 1, ByLength),
    B0 = pb(P0, _),
    assoc_to_list(ByTakes, Pairs),
    findall(m(F, D, Dl, T, P, W, Down),
            ( member(B-T, Pairs),
              B = pb(Pos, _),
              Dl is Pos - P0,
              get_assoc(B, ByPuts, P),
              get_assoc(B, ByLength, W),
              (   get_assoc(B, FromTop, Down0)
              ->  Down is Top - P0 + Down0
              ;   Down = 1000000
              ),
              get_assoc(G-B, Close, c(F, D))
            ),
            Metrics).

%!  belief_distances(+Trans, +Belief0, +TakeCost:nonneg, +PutCost:nonneg,
%!                   -Dist) is det.
%
%   Dist is an assoc from every belief one column reaches from Belief0
%   (over the transitions Trans of qgolog_blocks_belief_table) to the
%   least cost of a word that ends there, a take costing TakeCost and a
%   put PutCost.

belief_distances(Trans, B0, WT, WP, Dist) :-
    shortest(Trans, B0, WT, WP, Dist).

%   Shortest paths from B0 over the column's automaton, a take costing
%   WT and a put WP (Bellman-Ford; a column has few beliefs).
shortest(Trans, B0, WT, WP, Dist) :-
    list_to_assoc([B0-0], Dist0),
    relax_until_fixed(Trans, WT-WP, Dist0, Dist).

relax_until_fixed(Trans, W, Dist0, Dist) :-
    assoc_to_list(Dist0, Pairs),
    foldl(relax_from(Trans, W), Pairs, Dist0-false, Dist1-Changed),
    (   Changed == true
    ->  relax_until_fixed(Trans, W, Dist1, Dist)
    ;   Dist = Dist1
    ).

relax_from(Trans, WT-WP, B-C, S0, S) :-
    get_assoc(B, Trans, t(BT, BP)),
    (   BT == none
    ->  S1 = S0
    ;   CT is C + WT,
        improve(BT, CT, S0, S1)
    ),
    CP is C + WP,
    improve(BP, CP, S1, S).

improve(B, C, Dist0-Ch0, Dist-Ch) :-
    (   get_assoc(B, Dist0, C0), C0 =< C
    ->  Dist = Dist0, Ch = Ch0
    ;   put_assoc(B, Dist0, C, Dist), Ch = true
    ).

%   relaxed_best(+Metrics, +Least, -Best): the best closeness F-D over
%   ends whose changes of position sum to zero, or to a negative number
%   no less than Least (blocks destroyed), and L the largest of four
%   measures, each minimised over the ends of that closeness: the sum of
%   takes; the sum of puts minus changes; the longest word; and, when
%   blocks are destroyed, K plus the fewest non-absorbed letters of a
%   word through the top (the column of the last absorbed put must go up
%   to the top before, with puts other than the K, and from there to its
%   end after).  One knapsack over the sum of changes carries all four:
%   per sum, the best closeness and, for it, each measure's least value.
relaxed_best(Metrics, Least, Key) :-
    knapsack_bound(sums, Metrics, Least, Key).

%   knapsack_bound(+Cells, +Metrics, +Least, -Key): the knapsack over
%   the columns' ends; Cells is `sums` (a cell per sum of position
%   changes) or `sums_takes` (a cell per sum of changes and sum of the
%   fewest takes).  Each cell keeps its best closeness and, for it, each
%   measure's least value; its L is the largest measure.
knapsack_bound(Cells, Metrics, Least, k(F, D, L)) :-
    start_cell(Cells, C0),
    foldl(knapsack_column(Cells), Metrics, [C0-v(0, 0, 0, 0, 0, 1000000)], Sums),
    findall(K, valid_sum_key(Sums, Least, K), Ks),
    min_member(k(F, D, L), Ks).

%   The goals of the findall/3 calls here are predicates of their own, so
%   that their arithmetic is compiled (not called through is/2).
valid_sum_key(Sums, Least, k(F, D, X)) :-
    member(C-v(F, D, T, P, W, A), Sums),
    cell_sum(C, S),
    ( S =:= 0 ; S < 0, S >= Least ),
    (   S < 0
    ->  X is max(max(T, P), max(W, A - S))
    ;   X is max(max(T, P), W)
    ).

knapsack_column(Cells, Ms, Sums0, Sums) :-
    findall(E, own_entry(Cells, Ms, E), Own0),
    best_per_sum(Own0, Own),
    (   Cells == sums
    ->  slot_sums(Sums0, Own, Sums)
    ;   findall(E, sum_entry(Sums0, Own, E), Pairs),
        best_per_sum(Pairs, Sums)
    ).

%   slot_sums(+Sums0, +Own, -Sums): as best_per_sum/2 of every sum_entry/3
%   when the cells are the sums alone: each pair updates the slot of its
%   sum in place (no list of all pairs, no sort).
slot_sums(Sums0, Own, Sums) :-
    Sums0 = [Low0-_|_],
    last(Sums0, High0-_),
    Own = [OwnLow-_|_],
    last(Own, OwnHigh-_),
    Low is Low0 + OwnLow,
    Size is High0 + OwnHigh - Low + 1,
    functor(Slots, s, Size),
    (   member(S0-V0, Sums0),
        member(S1-V1, Own),
        I is S0 + S1 - Low + 1,
        sum_update(Slots, I, V0, V1),
        fail
    ;   true
    ),
    Slots =.. [_|Vs],
    filled_sums(Vs, Low, Sums).

sum_update(Slots, I, v(F0, D0, T0, P0, W0, A0), v(F1, D1, T1, P1, W1, A1)) :-
    F is F0 + F1, D is D0 + D1,
    T is T0 + T1, P is P0 + P1,
    W is max(W0, W1), A is min(A0, A1),
    slot_best_update(Slots, I, F, D, T, P, W, A).

%   slot_best_update(+Slots, +I:integer, +F, +D, +T, +X, +W, +A): a
%   knapsack cell in argument I of Slots (unbound when empty) takes
%   the choice v(F, D, T, X, W, A): its closeness F-D when better than
%   the cell's, each measure's least value when the same, nothing when
%   worse.  The cell is updated with nb_setarg/3.

slot_best_update(Slots, I, F, D, T, X, W, A) :-
    arg(I, Slots, Old),
    (   var(Old)
    ->  nb_setarg(I, Slots, v(F, D, T, X, W, A))
    ;   Old = v(F0, D0, T0, X0, W0, A0),
        (   F-D @< F0-D0
        ->  nb_setarg(I, Slots, v(F, D, T, X, W, A))
        ;   F-D == F0-D0
        ->  T2 is min(T0, T), X2 is min(X0, X), W2 is min(W0, W),
            A2 is min(A0, A),
            nb_setarg(I, Slots, v(F, D, T2, X2, W2, A2))
        ;   true
        )
    ).

filled_sums([], _, []).
filled_sums([V|Vs], S, Sums) :-
    S1 is S + 1,
    (   var(V)
    ->  filled_sums(Vs, S1, Sums)
    ;   Sums = [S-V|Sums1],
        filled_sums(Vs, S1, Sums1)
    ).

own_entry(Cells, Ms, C-v(F, D, T, X, W, Down)) :-
    member(m(F, D, Dl, T, P, W, Down), Ms),
    own_cell(Cells, Dl, T, C),
    X is P - Dl.

sum_entry(Sums0, Own, C-v(F, D, T, P, W, A)) :-
    member(C0-v(F0, D0, T0, P0, W0, A0), Sums0),
    member(C1-v(F1, D1, T1, P1, W1, A1), Own),
    add_cells(C0, C1, C),
    F is F0 + F1, D is D0 + D1,
    T is T0 + T1, P is P0 + P1,
    W is max(W0, W1), A is min(A0, A1).

start_cell(sums, 0).
start_cell(sums_takes, 0-0).

own_cell(sums, Dl, _, Dl).
own_cell(sums_takes, Dl, T, Dl-T).

add_cells(S0-T0, S1-T1, S-T) :-
    !,
    S is S0 + S1,
    T is T0 + T1.
add_cells(S0, S1, S) :-
    S is S0 + S1.

cell_sum(S-_, S) :- !.
cell_sum(S, S).

%   Per sum, the entries of the best closeness, each measure minimised.
best_per_sum(Pairs, Best) :-
    msort(Pairs, Sorted),
    best_runs(Sorted, Best).

best_runs([], []).
best_runs([S-v(F, D, T, P, W, A)|Ps], [S-v(F, D, T1, P1, W1, A1)|Bs]) :-
    same_best(Ps, S, F, D, T, P, W, A, T1, P1, W1, A1, Rest),
    best_runs(Rest, Bs).

same_best([S1-V|Ps], S, F, D, T0, P0, W0, A0, T, P, W, A, Rest) :-
    S1 == S,
    !,
    (   V = v(F1, D1, T1, P1, W1, A1), F1 == F, D1 == D
    ->  T2 is min(T0, T1), P2 is min(P0, P1),
        W2 is min(W0, W1), A2 is min(A0, A1)
    ;   T2 = T0, P2 = P0, W2 = W0, A2 = A0
    ),
    same_best(Ps, S, F, D, T2, P2, W2, A2, T, P, W, A, Rest).
same_best(Ps, _, _, _, T, P, W, A, T, P, W, A, Ps).

%!  coupled_bound(+Relaxed, -Key) is det.
%
%   The same bound, with the sum of takes kept exact per knapsack cell
%   instead of minimised on its own: the cells are (sum of changes, sum
%   of the fewest takes), and each
%   cell's L is the largest of its takes and the other measures' least
%   values in it.  Slower (the cells are many), so words_plan/5 computes
%   it only when no plan meets the first bound.  E.g. [large,large,large,
%   medium,zero] -> [small,zero,zero,zero,zero]: 28 takes in one choice
%   of ends and 28 = absorbed puts plus the last absorber's way in
%   another, but 29 in every single one.
coupled_bound(relaxed(Metrics, Least), Key) :-
    knapsack_bound(sums_takes, Metrics, Least, Key).
