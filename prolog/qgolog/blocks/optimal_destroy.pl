:- module(qgolog_blocks_optimal_destroy,
          [ destroy_plan/5,             % +Scale, +Observed, +Goal, -Plan, -Key
            destroy_plan_of_types/6,    % +Scale, +Observed, +Goal, +Types, -Plan, -Key
            destroy_lower_bound/4       % +Scale, +Observed, +Goal, -Key
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Shortest plans that destroy blocks, over column types

In the paper model blocks are destroyed only by puts on a column at the
top prototype (the put is absorbed).  This module finds, in time linear
in the columns (plus knapsacks whose size depends on the scale only),
a shortest plan to a closest situation when the plan must destroy
blocks: the unreachable goals whose closest situation empties columns
into one column at the top, and reachable goals whose plan needs an
absorbing column together with a choice of ends (lenders, a closest-
situation-like trade-off).  The types (observed quality x goal) and
their ends are those of qgolog_blocks_optimal_types.

**A bound on every plan.**  Let a plan of L moves end with column i in
end e_i, S = sum of the ends' changes of position.  S =< 0 and S = -K,
K the number of absorbed puts.

  - K = 0 (nothing destroyed): L >= sum T(e_i), the fewest takes of
    each end (the bound of qgolog_blocks_optimal_types, with S = 0).
  - K > 0: let X be the column of the last absorbed put, at the top
    (position Top) right after it; no block is destroyed after, so
    S >= Top - Sum0 + sum over i \= X of Lowest_i (Lowest_i the lowest
    position column i reaches): S in Least_X .. -1.  L >= sum over i \= X
    of T(e_i) + Tx(e_X), Tx the fewest takes from the top to e_X
    (measure a).  And L >= K + Vx(e_X), Vx = (Top - Start_X) + the
    fewest letters from the top to e_X (measure b): the K absorbed
    puts, X's puts that are not absorbed (at least Top - Start_X) and
    X's letters after the last absorbed put are different moves
    (plan_bound.pl states the same per column).

So, per type of X, the least k(F, D, L) of the class is at least the
larger (standard order) of the least k(F, D, measure a) and the least
k(F, D, measure b) over ends with S in Least_X .. -1: two knapsacks over
the types with their counts (knapsack_window/5 of
qgolog_blocks_optimal_knapsack, with X a group of one column whose ends
are those reachable from the top).  The bound on every plan is the least
of these over the types of X and of the class K = 0.  The classes are
taken in order of their LP bounds and each is searched only up to the
best so far (a class whose LP bound is above it cannot be the least).
The method applies only when a destroying class is the least (the class
K = 0 is searched with the destroying bound as target and must not be
below it).

**A plan meeting it.**  X's word is p^r [absorb K] t^m p^q (r = Top -
Start_X, m takes from the top straight down, then q puts when its end
is a tie reached from below, m and m + q its fewest takes and letters
from the top; ends with q = 0 are tried first); every other
column has a one-turn word of its end with the fewest takes (n, t, p,
tp, pt: qgolog_blocks_optimal_types).  The ends are chosen by the same
knapsacks restricted to these words, with the bound as target.  X's m
takes need m puts on other columns after the last absorbed put: if the
others' words have fewer puts P, E = m - P blocks are lent, columns
turning their word t^a p^b into t^(a+e) p^(b+e) (same end, checked
with the model), which lend e blocks to X before and get them back
after.  The plan has max(measure a, measure b) moves of its choice of
ends; the words are interleaved by Johnson's rule
(qgolog_blocks_optimal_types:words_moves/2), X's last q puts come from
takes of pure givers done at the very end, and the plan is replayed
against the model (every take allowed, no move from a column to
itself, the closeness and length promised).  It is returned only when its closeness and length
are the bound, so it is optimal; otherwise destroy_plan/5 fails and the
caller falls back on its exact per-column methods.

    ?- paper_scale(S), length(O, 70), maplist(=(large), O),
       length(G, 70), maplist(=(zero), G),
       destroy_plan(S, O, G, P, K).
    K = k(1, 3, 759).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/plan_bound), [belief_distances/5]).
:- use_module(library(qgolog/blocks/words), [take_chain/3, put_chain/3]).
:- use_module(library(qgolog/blocks/optimal_types),
              [column_types/4, words_interleave/2, words_runs/5, runs_moves/4,
               cost_key/3,
               key_cost/3]).
:- use_module(library(qgolog/blocks/optimal_knapsack)).
:- use_module(library(qgolog/blocks/optimal_replay)).

%!  destroy_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!               -Plan:list, -Key) is semidet.
%
%   Plan is a shortest plan to a closest situation, Key = k(Failing,
%   Distance, Moves) its end, when the least lower bound of the module
%   comment is a destroying class and a plan of the module comment's
%   shape meets it (then Plan is optimal); fails otherwise.  The input
%   is trusted (qgolog_blocks_optimal checks it).

destroy_plan(Scale, Observed, Goal, Plan, Key) :-
    column_types(Scale, Observed, Goal, Types),
    destroy_plan_of_types(Scale, Observed, Goal, Types, Plan, Key).

%!  destroy_plan_of_types(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                        +Types:list, -Plan:list, -Key) is semidet.
%
%   As destroy_plan/5, with the column types of
%   qgolog_blocks_optimal_types:column_types/4 already computed.

destroy_plan_of_types(Scale, Observed, Goal, Types, Plan, Key) :-
    destroy_data(Scale, Observed, Goal, Types, Data),
    data_bound(Data, Bound, Classes),
    member(X-Bound, Classes),
    member(XWords, [straight, turn]),
    member(Measure, [a, b]),
    class_plan(Data, X, Measure, XWords, Bound, Plan),
    !,
    Key = Bound.

%!  destroy_lower_bound(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                      -Key) is semidet.
%
%   Key = k(Failing, Distance, Moves) is a lower bound (standard order)
%   on the end of every plan, when some plan must or may destroy blocks
%   and the destroying classes of the module comment give the least
%   bound; fails when that is not proven.

destroy_lower_bound(Scale, Observed, Goal, Key) :-
    column_types(Scale, Observed, Goal, Types),
    destroy_data(Scale, Observed, Goal, Types, Data),
    data_bound(Data, Key, _).

%   ---------------------------------------------------------------
%   Types, their ends, and the ends from the top
%   ---------------------------------------------------------------

%   data(Types, Top, Sum0, SumLowest, Weights, N): Types a list of
%   dt(Id, N, Start, Indices, Ends, XEnds, Lowest, Coded) where XEnds
%   are x(E, F, D, Dl, Tx, Vx, Chain) for the ends reachable from the
%   top (Chain = c(A, B) when A takes straight down from the top, then B
%   puts, none absorbed, end there with the fewest takes A and letters
%   A + B from the top; else none),
%   and Coded = c(Trans, Close, Goal, Start belief, End beliefs).
destroy_data(Scale, Observed, Goal, Types0,
             data(Types, Top, Sum0, SumLowest, W, N)) :-
    ObsT =.. [o|Observed],
    GoalT =.. [g|Goal],
    maplist(type_data(Scale, ObsT, GoalT), Types0, Types),
    Types = [dt(_, _, _, _, _, _, _, c(Trans1, _, _, B1, _))|_],
    put_chain(Trans1, B1, Up1),
    last([B1|Up1], pb(Top, _)),
    foldl(type_sums, Types, 0-0-0, Sum0-SumLowest-N),
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    W2 is (N + 3) * (Top + 1) + 1,
    W1 is (N * NQ + 1) * W2,
    W = w(W1, W2).

type_data(Scale, ObsT, GoalT, ty(Id, N, S, Is, Ends),
          dt(Id, N, S, Is, Ends, XEnds, Lowest, c(Trans, Close, G, B0, EndBs))) :-
    Is = [I|_],
    arg(I, ObsT, Q),
    arg(I, GoalT, G),
    observed_belief(Scale, Q, B0),
    belief_table(Scale, [G], [B0], table(Trans, Close)),
    belief_distances(Trans, B0, 1, 0, ByT),
    assoc_to_keys(ByT, EndBs),
    put_chain(Trans, B0, Up),
    last([B0|Up], TopB),
    TopB = pb(Top, _),
    belief_distances(Trans, TopB, 1, 0, TT),
    belief_distances(Trans, TopB, 1, 1, TL),
    take_chain(Trans, TopB, DownTop),
    foldl(x_end(Trans, TT, TL, DownTop, TopB, Top, S), Ends, EndBs, XEnds, []),
    foldl(min_end_dl, Ends, 1000000000, MinDl),
    Lowest is S + MinDl.

x_end(Trans, TT, TL, DownTop, TopB, Top, S, e(E, F, D, Dl, _, _), B, X0, X) :-
    (   get_assoc(B, TT, Tx)
    ->  get_assoc(B, TL, Lx),
        Vx is Top - S + Lx,
        Bx is Lx - Tx,
        (   x_chain(Trans, DownTop, TopB, Tx, Bx, B)
        ->  Chain = c(Tx, Bx)
        ;   Chain = none
        ),
        X0 = [x(E, F, D, Dl, Tx, Vx, Chain)|X]
    ;   X0 = X
    ).

%   From the top, A takes straight down then B puts (none absorbed) end
%   in belief B.
x_chain(Trans, DownTop, TopB, A, Bx, B) :-
    (   A =:= 0
    ->  BT = TopB
    ;   nth1(A, DownTop, BT)
    ),
    (   Bx =:= 0
    ->  BT == B
    ;   put_chain(Trans, BT, Up),
        nth1(Bx, Up, B1),
        B1 == B
    ).

min_end_dl(e(_, _, _, Dl, _, _), M0, M) :-
    M is min(M0, Dl).

type_sums(dt(_, N, S, _, _, _, Lowest, _), S0-L0-N0, S1-L1-N1) :-
    S1 is S0 + N * S,
    L1 is L0 + N * Lowest,
    N1 is N0 + N.

%   ---------------------------------------------------------------
%   The bound
%   ---------------------------------------------------------------

%   data_bound(+Data, -Bound, -Classes): Classes the X-Key of the types
%   of X whose destroying class was computed (the others' LP bounds are
%   above Bound); Bound the least key, checked against the class K = 0.
%   The classes are taken in order of their LP bounds, each searched
%   only for keys up to the best so far.
data_bound(Data, Bound, Classes) :-
    Data = data(Types, _, _, _, W, _),
    findall(LB-X, ( member(dt(X, _, _, _, _, _, _, _), Types),
                    class_lp(Data, X, LB) ),
            Cands0),
    keysort(Cands0, Cands),
    exact_classes(Cands, Data, none, Classes),
    pairs_values(Classes, Keys),
    min_member(Bound, Keys),
    key_cost(W, Bound, Target),
    no_destroy_not_below(Data, Target).

%   class_lp(+Data, +X, -LB): the larger LP bound of the two measures of
%   the class of X (in cost units); fails when the class is empty.
class_lp(Data, X, LB) :-
    class_window(Data, X, Least),
    Least =< -1,
    Data = data(Types, _, _, _, W, _),
    maplist(measure_lp(Data, X, Least, Types, W), [a, b], LBs),
    max_list(LBs, LB),
    LB \== inf.

measure_lp(_, X, Least, Types, W, Measure, LB) :-
    class_groups(Measure, bound, X, Types, W, Groups, Base),
    Lo is Least - Base,
    Hi is -1 - Base,
    knapsack_window_lp(Groups, Lo, Hi, LB0),
    (   LB0 == -inf
    ->  LB = -1
    ;   LB0 == inf
    ->  LB = inf
    ;   LB is ceiling(LB0)
    ).

class_window(data(Types, Top, Sum0, SumLowest, _, _), X, Least) :-
    memberchk(dt(X, _, _, _, _, _, LowestX, _), Types),
    Least is Top - Sum0 + SumLowest - LowestX.

exact_classes([], _, _, []).
exact_classes([LB-X|Cs], Data, Best0, Classes) :-
    (   Best0 \== none,
        LB > Best0
    ->  Classes = []
    ;   class_bound(Data, X, Best0, Key),
        Key \== unknown,
        (   Key == none
        ->  Best = Best0,
            Classes = Classes1
        ;   Data = data(_, _, _, _, W, _),
            key_cost(W, Key, Cost),
            (   Best0 == none
            ->  Best = Cost
            ;   Best is min(Best0, Cost)
            ),
            Classes = [X-Key|Classes1]
        ),
        exact_classes(Cs, Data, Best, Classes1)
    ).

%   class_bound(+Data, +X, +Target, -Key): Key the bound of the class of
%   plans whose last absorbed put is on a column of type X, `none` if
%   that class is empty or its bound above the cost Target (`none`: no
%   limit), `unknown` if a knapsack's proof does not apply.
class_bound(Data, X, Target, Key) :-
    class_window(Data, X, Least),
    (   Least > -1
    ->  Key = none
    ;   measure_key(Data, X, a, bound, Least, Target, KA),
        (   KA == none
        ->  Key = none
        ;   KA == unknown
        ->  Key = unknown
        ;   measure_key(Data, X, b, bound, Least, Target, KB),
            (   atom(KB)
            ->  Key = KB
            ;   KA @>= KB
            ->  Key = KA
            ;   Key = KB
            )
        )
    ).

measure_key(Data, X, Measure, Which, Least, Target, Key) :-
    Data = data(Types, _, _, _, W, _),
    (   class_groups(Measure, Which, X, Types, W, Groups, Base)
    ->  Lo is Least - Base,
        Hi is -1 - Base,
        knapsack_window(Groups, Lo, Hi, Target, Result),
        result_key(W, Result, Key)
    ;   Key = none
    ).

result_key(W, found(Cost, _), Key) :-
    !,
    cost_key(W, Cost, Key).
result_key(_, Result, Result).

%   The class K = 0 (nothing destroyed, S = 0) has no key below the
%   cost Target.
no_destroy_not_below(Data, Target) :-
    Data = data(Types, _, _, _, W, _),
    class_groups(a, bound, none, Types, W, Groups, Base),
    Zero is -Base,
    knapsack_window(Groups, Zero, Zero, Target, Result),
    (   Result == none
    ->  true
    ;   Result = found(Cost, _)
    ->  Cost >= Target
    ).

%   class_groups(+Measure, +Which, +X, +Types, +Weights, -Groups, -Base):
%   the knapsack groups g(Id, Count, Options) of the class of X (X =
%   none: the class K = 0), Options o(E, Weight, Cost) with Weight = Dl
%   - the group's least Dl, Base the sum of the least Dls (so S = Base +
%   sum of weights).  Which = bound (all ends) or plan (ends with a
%   word; X's ends straight down from the top).  X is group 0 of one
%   column.  Fails when a group has no option.
class_groups(Measure, Which, X, Types, w(W1, W2), Groups, Base) :-
    foldl(type_group(Measure, Which, X, W1, W2), Types, Groups0-0, []-Base0),
    (   X == none
    ->  Groups = Groups0, Base = Base0
    ;   memberchk(dt(X, _, _, _, _, XEnds, _, _), Types),
        findall(E-Dl-C,
                ( member(x(E, F, D, Dl, Tx, Vx, Chain), XEnds),
                  x_used(Which, Chain),
                  x_cost(Measure, W1, W2, F, D, Dl, Tx, Vx, C) ),
                XOpts0),
        options_group(0, 1, XOpts0, GX, MinX),
        Groups = [GX|Groups0],
        Base is Base0 + MinX
    ).

type_group(Measure, Which, X, W1, W2, dt(Id, N, _, _, Ends, _, _, _),
           G0-B0, G-B) :-
    (   Id == X
    ->  N1 is N - 1
    ;   N1 = N
    ),
    (   N1 =:= 0
    ->  G0 = G, B = B0
    ;   findall(E-Dl-C,
                ( member(e(E, F, D, Dl, T, Word), Ends),
                  word_used(Which, Word),
                  end_cost(Measure, W1, W2, F, D, Dl, T, C) ),
                Opts0),
        options_group(Id, N1, Opts0, Group, MinDl),
        G0 = [Group|G],
        B is B0 + N1 * MinDl
    ).

options_group(Id, N, Opts0, g(Id, N, Opts), MinDl) :-
    Opts0 \== [],
    foldl([_-Dl-_, M0, M]>>(M is min(M0, Dl)), Opts0, 1000000000, MinDl),
    findall(o(E, Wt, C), ( member(E-Dl-C, Opts0), Wt is Dl - MinDl ), Opts).

word_used(bound, _).
word_used(plan(_), Word) :-
    Word \== none.

x_used(bound, _).
x_used(plan(straight), c(_, 0)).
x_used(plan(turn), c(_, _)).


end_cost(a, W1, W2, F, D, _, T, C) :-
    C is W1 * F + W2 * D + T.
end_cost(b, W1, W2, F, D, Dl, _, C) :-
    C is W1 * F + W2 * D - Dl.

x_cost(a, W1, W2, F, D, _, Tx, _, C) :-
    C is W1 * F + W2 * D + Tx.
x_cost(b, W1, W2, F, D, Dl, _, Vx, C) :-
    C is W1 * F + W2 * D - Dl + Vx.

%   ---------------------------------------------------------------
%   The plan of a class
%   ---------------------------------------------------------------

class_plan(Data, X, Measure, XWords, Bound, Plan) :-
    Data = data(Types, Top, _, _, W, N),
    class_window(Data, X, Least),
    Bound = k(F, D, L),
    key_cost(W, Bound, Target),
    class_groups(Measure, plan(XWords), X, Types, W, Groups, Base),
    Lo is Least - Base,
    Hi is -1 - Base,
    knapsack_window(Groups, Lo, Hi, Target, found(Cost, Counts)),
    cost_key(W, Cost, k(F, D, _)),
    class_sums(Types, X, Counts, sums(TO, PO, S, XI, XS, c(A, B))),
    K is -S,
    K >= 1,
    R is Top - XS,
    E is max(0, A - PO),
    L =:= TO + E + A,
    class_words(Types, X, Counts, E, Words1),
    PX is R + K,
    (   A > 0
    ->  XWord = w(XI, pt, A, PX)
    ;   XWord = w(XI, p, 0, PX)
    ),
    trailing_takes(B, Words1, Words2, Trail),
    Words = [XWord|Words2],
    L1 is L - B,
    words_interleave(Words, L1),
    words_runs(Words, Takes, Trail, Puts, XPuts),
    (   B > 0
    ->  XPuts = [XI-B]
    ;   XPuts = []
    ),
    replay_key(Types, N, Takes, Puts, k(F, D, L)),
    runs_moves(Takes, Puts, Plan, []).

%   trailing_takes(+B, +Words0, -Words, -Trail): X's last B puts come
%   from takes of pure givers (t) or of words that end with takes (pt),
%   taken out of their words and done at the end, after X's takes:
%   Trail a list of Column-Count.
trailing_takes(B, Words0, Words, Trail) :-
    (   B =:= 0
    ->  Words = Words0, Trail = []
    ;   Words0 = [W0|Ws0],
        (   W0 = w(I, Shape, T, P),
            memberchk(Shape, [t, pt]),
            T > 0
        ->  Y is min(B, T),
            T1 is T - Y,
            shape_without_takes(Shape, T1, Shape1),
            Words = [w(I, Shape1, T1, P)|Ws],
            Trail = [I-Y|Trail1],
            B1 is B - Y
        ;   Words = [W0|Ws],
            Trail = Trail1,
            B1 = B
        ),
        trailing_takes(B1, Ws0, Ws, Trail1)
    ).

shape_without_takes(t, T, Shape) :-
    (   T =:= 0
    ->  Shape = n
    ;   Shape = t
    ).
shape_without_takes(pt, T, Shape) :-
    (   T =:= 0
    ->  Shape = p
    ;   Shape = pt
    ).

%   class_sums(+Types, +X, +Counts, -Sums): for the knapsack's choice
%   Counts (Type-End-Count, X's end as 0-End-1), Sums = sums(Takes,
%   Puts, S, XColumn, XStart, XWord) of the columns other than X (their
%   words' takes and puts), S the sum of all ends' Dl, XWord = c(A, B)
%   (X's takes and puts from the top).
class_sums(Types, X, Counts, sums(TO, PO, S, XI, XS, XW)) :-
    memberchk(0-XE-1, Counts),
    memberchk(dt(X, _, XS, [XI|_], _, XEnds, _, _), Types),
    memberchk(x(XE, _, _, XDl, _, _, XW), XEnds),
    foldl(count_sums(Types), Counts, s(0, 0, XDl), s(TO, PO, S)).

count_sums(Types, Id-E-Cnt, s(T0, P0, S0), s(T1, P1, S1)) :-
    (   Id == 0
    ->  T1 = T0, P1 = P0, S1 = S0
    ;   memberchk(dt(Id, _, _, _, Ends, _, _, _), Types),
        memberchk(e(E, _, _, Dl, _, w(_, T, P)), Ends),
        T1 is T0 + Cnt * T,
        P1 is P0 + Cnt * P,
        S1 is S0 + Cnt * Dl
    ).

%   class_words(+Types, +X, +Counts, +E, -Words): the words of the
%   columns other than X, w(I, Shape, T, P), for the choice Counts, in
%   order of type, end and column; E blocks are lent by the first
%   columns that can lend (each the most it can, up to what is still to
%   lend): their word t^a p^b (or n, t, p) becomes t^(a+e) p^(b+e) with
%   the same end.  Fails when the columns cannot lend E.
class_words(Types, X, Counts, E, Words) :-
    foldl(type_words(Types, X, Counts), Types, Words-E, []-0).

type_words(Types, X, Counts, dt(Id, _, _, Is0, Ends, _, _, _), W0-E0, W-E) :-
    (   Id == X
    ->  Is0 = [_|Is]
    ;   Is = Is0
    ),
    findall(End-Cnt, member(Id-End-Cnt, Counts), ECs),
    foldl(end_columns(Types, Id, Ends), ECs, Is-W0-E0, Rest-W-E),
    Rest == [].

end_columns(Types, Id, Ends, End-Cnt, Is0-W0-E0, Is-W-E) :-
    memberchk(e(End, _, _, _, _, w(Shape, T, P)), Ends),
    (   E0 > 0
    ->  lend_amounts(Types, Id, End, Shape, T, P, As)
    ;   As = []
    ),
    group_words(Cnt, Is0, Is, Shape, T, P, As, W0, W, E0, E).

group_words(Cnt, Is0, Is, Shape, T, P, As, W0, W, E0, E) :-
    (   Cnt =:= 0
    ->  Is = Is0, W = W0, E = E0
    ;   Is0 = [I|Is1],
        W0 = [Word|W1],
        (   E0 > 0, member(A, As), A =< E0
        ->  T1 is T + A,
            P1 is P + A,
            Word = w(I, tp, T1, P1),
            E1 is E0 - A
        ;   Word = w(I, Shape, T, P),
            E1 = E0
        ),
        Cnt1 is Cnt - 1,
        group_words(Cnt1, Is1, Is, Shape, T, P, As, W1, W, E1, E)
    ).

%   The amounts a column of type Id at end End can lend, largest first.
lend_amounts(Types, Id, End, Shape, T, P, As) :-
    memberchk(dt(Id, _, _, _, _, _, _, c(Trans, _, _, B0, EndBs)), Types),
    nth1(End, EndBs, EndB),
    take_chain(Trans, B0, Down),
    length(Down, Cap),
    findall(A, ( between(1, Cap, A0),
                 A is Cap + 1 - A0,
                 lends(Shape, Trans, Down, T, P, A, EndB) ),
            As).

lends(Shape, Trans, Down, T, P, A, EndB) :-
    memberchk(Shape, [n, t, p, tp]),
    T1 is T + A,
    P1 is P + A,
    nth1(T1, Down, BT),
    put_chain(Trans, BT, Up),
    nth1(P1, Up, B1),
    B1 == EndB.

%   replay_key(+Types, +N, +TakeRuns, +PutRuns, +Key): the plan that
%   runs_moves/4 makes of the runs, replayed against the model on the N
%   columns a run at a time (qgolog_blocks_optimal_replay), ends with the
%   closeness and length of Key.
replay_key(Types, N, Takes, Puts, k(F, D, L)) :-
    maplist(type_table, Types, Tables),
    foldl(add_run, Takes, 0, L1),
    L1 =:= L,
    runs_replay_closeness(Tables, N, Takes, Puts, F1-D1),
    F1-D1 == F-D.

add_run(_-K, L0, L) :-
    L is L0 + K.

type_table(dt(_, _, _, Is, _, _, _, c(Trans, Close, G, B0, _)),
           tt(Trans, Close, G, B0, Is)).

