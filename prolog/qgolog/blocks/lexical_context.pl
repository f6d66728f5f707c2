:- module(qgolog_blocks_lexical_context,
          [ scale_context/3,            % +Scale, +Beliefs0, -Context
            context_ids/3,              % +Context, +Observed, -Ids
            pair_context/4,             % +Context, +Goal, ?Target, -PairContext
            on_target/2,                % +PairContext, +Ids
            ids_closeness/3,            % +PairContext, +Ids, -FailDist
            replay_ids/4,               % +PairContext, +Plan, +Ids0, -Ids
            column_types/3,             % +PairContext, +Ids, -Types
            state_key/3,                % +PairContext, +Ids, -Key
            moved_ids/5,                % +PairContext, +Ids, +X, +Y, -Ids1
            strong_lower/4,             % +PairContext, +Ids, +Memo, -H
            strong_lower/5,             % +PairContext, +Ids, +Moved, +Memo, -H
            unmoved_codes/3,            % +Moved, +Codes, -Rest
            strong_best/5,              % +PairContext, +Which, +Ids, +Memo, -Best
            without_knapsack/2          % +PairContext0, -PairContext
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The figures of the lexical planner: beliefs, closeness, codes

qgolog_blocks_lexical searches joint beliefs of the columns, each column
belief numbered 1..K.  This module computes, once per scale, each
belief's successor after a take and after a put, its closeness to each
goal quality and, per goal and closeness, the figures of an admissible
lower bound on the moves still needed (its options: the bound itself is
qgolog_blocks_lexical_bound's, and the knapsack bound of
qgolog_blocks_lexical_knapsack is reached through strong_lower/4,5);
and, per (observation, goal) pair, the columns' codes: two columns with
the same goal and belief are interchangeable for the distance to the
target, so a state's key is the multiset of its columns' codes.

The bound (qgolog_blocks_lexical_bound) takes the least, over the ways to make the target's closeness
from per-column outcomes (each an interval Low..High of end positions),
of a bound for reaching those intervals.  Every column must end inside
its interval, so the plan has at least the needed takes and the needed
puts.  When the positions sum above the sum of the Highs, blocks must be
destroyed by puts absorbed at the top (T).  Let X be the column at the
top at the last absorbed put: it had to rise to the top (T - P_X puts)
and comes down to its interval (T - High_X takes); after that moment the
sum of positions is kept, so the other columns stood at positions
summing to at most their Highs + High_X - T, and took at least their
positions now minus that.  The bound is the least over the candidates
X.  Positions summing below the Lows cannot rise: no plan.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/lexical_knapsack)).

%!  scale_context(+Scale, +Beliefs0:list, -Context) is det.
%
%   Context is sc(Scale, Index, TakeT, PutT, Top, K, Goals): the beliefs
%   reachable from Beliefs0, numbered 1..K (Index: assoc belief -> id);
%   TakeT, PutT: terms of arity K with the id after a take (0:
%   impossible) and after a put; Top the top position; Goals a list of
%   Quality-g(Number, Close, Options) for every quality of Scale, Close
%   a term of arity K with k(Fail, Dist) of each belief for that goal and
%   Options a term of arity K with the outcomes each belief can reach
%   (belief_options/3).

scale_context(Scale, Bs0, sc(Scale, Index, TakeT, PutT, Top, K, Goals)) :-
    scale_quality_names(Scale, GoalSet),
    belief_table(Scale, GoalSet, Bs0, table(Trans, _)),
    assoc_to_keys(Trans, Beliefs),
    length(Beliefs, K),
    numlist(1, K, Ids),
    pairs_keys_values(IdPairs, Beliefs, Ids),
    list_to_assoc(IdPairs, Index),
    maplist(transition_ids(Trans, Index), Beliefs, Takes, Puts),
    TakeT =.. [t|Takes],
    PutT =.. [p|Puts],
    scale_granularity(Scale, G),
    scale_top_index(Scale, TopIndex),
    Top is G * TopIndex,
    last(Scale.qualities, q(TopQuality, _, _)),
    get_assoc(pb(Top, TopQuality), Index, TopId),
    walk_table(K, TakeT, PutT, takes, TakeW),
    walk_table(K, TakeT, PutT, puts, PutW),
    numlist(1, K, AllIds),
    maplist(put_predecessors(K, PutT), AllIds, Preds),
    PredT =.. [p|Preds],
    W = w(TakeW, PutW, TopId, PredT),
    findall(P, member(pb(P, _), Beliefs), Ps),
    PosT =.. [p|Ps],
    knapsack_tables(K, TakeT, PutT, PosT, TakeW, PutW, Kt),
    length(GoalSet, NG),
    NG1 is NG - 1,
    numlist(0, NG1, GoalNumbers),
    maplist(goal_entry(Scale, Beliefs, W, Kt), GoalSet, GoalNumbers, Goals0),
    code_table(Goals0, 4, K, NG, CodeEnds),
    plain_ends(CodeEnds, PlainEnds),
    code_table(Goals0, 3, K, NG, CodeOptions),
    Goals = goals(Goals0, strong(s(CodeEnds, Kt, 1), s(PlainEnds, Kt, 2)),
                  CodeOptions).

%!  context_ids(+Context, +Observed:list(atom), -Ids:list(integer)) is det.
%
%   The belief ids of the columns observed as Observed.

context_ids(sc(Scale, Index, _, _, _, _, _), Observed, Ids) :-
    maplist(observed_id(Scale, Index), Observed, Ids).

observed_id(Scale, Index, Q, Id) :-
    observed_belief(Scale, Q, B),
    get_assoc(B, Index, Id).

%   plain_ends(+CodeEnds, -PlainEnds): the knapsack's ends without the
%   constraint of a last put: only each change's best end (of flag 0,
%   or of flag 1 where that one dominates it), counted as if it ended
%   with a put.
plain_ends(CodeEnds, PlainEnds) :-
    CodeEnds =.. [F|Lists],
    maplist(plain_list, Lists, Plains),
    PlainEnds =.. [F|Plains].

plain_list(List, Plain) :-
    findall(e(Dl, Fl, D, T, X, W, A, B, 1),
            (   member(e(Dl, Fl, D, T, X, W, A, B, 0), List)
            ;   member(e(Dl, Fl, D, T, X, W, A, B, 1), List),
                \+ memberchk(e(Dl, _, _, _, _, _, _, _, 0), List)
            ),
            Plain0),
    msort(Plain0, Plain).

%   code_table(+Goals, +Arg, +K, +NG, -Table): argument Arg of the goal
%   entries g(Number, Close, Options, Ends), a term of arity K (per
%   belief), as one term whose argument Code is that of the column code
%   Code (goal number times K+1 plus belief id).
code_table(Goals, Arg, K, NG, Table) :-
    Base is NG * (K + 1),
    functor(Table, c, Base),
    forall(( member(_-G, Goals),
             arg(1, G, Number),
             arg(Arg, G, PerBelief),
             between(1, K, Id),
             arg(Id, PerBelief, Value) ),
           ( Code is Number * (K + 1) + Id,
             nb_setarg(Code, Table, Value) )),
    Table =.. [_|Args],
    maplist(unset_empty, Args).

unset_empty(A) :-
    (   var(A)
    ->  A = []
    ;   true
    ).

goal_entry(Scale, Beliefs, W, Kt, Goal, Number,
           Goal-g(Number, Close, Options, Strong)) :-
    goal_close(Scale, Beliefs, Goal, Close),
    Close =.. [k|Ks],
    sort(Ks, Kinds),
    length(Beliefs, K),
    numlist(1, K, Ids),
    pairs_keys_values(IdKs, Ids, Ks),
    findall(P, member(pb(P, _), Beliefs), Ps),
    PosT =.. [p|Ps],
    maplist(belief_options(Kinds, IdKs, PosT, W), Ids, OptionLists),
    maplist(options_entry, OptionLists, Entries),
    Options =.. [o|Entries],
    W = w(_, _, TopId, _),
    goal_knapsack(Kt, TopId, Close, Strong).

%   The beliefs other than E after which a put gives E.
put_predecessors(K, PutT, E, Preds) :-
    findall(B, ( between(1, K, B), B =\= E, arg(B, PutT, E) ), Preds).

%   A belief's options, those in which the goal test holds, its
%   position, its only option in which the goal test holds (`none` or
%   `many` when there is not exactly one), and the least and greatest
%   figures of both lists of options (column_figures/6).
options_entry(List, e(List, Zeros, P, Zero, OwnAll, OwnZeros, MergedAll,
                      MergedZeros)) :-
    include(zero_failing, List, Zeros),
    merged_options(List, MergedAll),
    merged_options(Zeros, MergedZeros),
    foldl(option_figures, List, s(inf, -1, inf, -1, inf, inf, inf), OwnAll),
    foldl(option_figures, Zeros, s(inf, -1, inf, -1, inf, inf, inf), OwnZeros),
    (   Zeros == []
    ->  Zero = none
    ;   Zeros = [Zero0]
    ->  Zero = Zero0
    ;   Zero = many
    ),
    (   List = [f(_, _, _, _, P, _, _, _, _, _, _)|_]
    ->  true
    ;   P = 0                           % no option: the column fails
    ).

%   The least and greatest figures of a list of options (options_entry/2).
option_figures(f(F, D, NT, NP, _, _, L, _, _, _, _), s(F0, F1, D0, D1, T0, P0, L0),
               s(F2, F3, D2, D3, T2, P2, L2)) :-
    F2 is min(F0, F), F3 is max(F1, F),
    D2 is min(D0, D), D3 is max(D1, D),
    T2 is min(T0, NT), P2 is min(P0, NP), L2 is min(L0, L).

transition_ids(Trans, Index, B, Take, Put) :-
    get_assoc(B, Trans, t(BT, BP)),
    (   BT == none
    ->  Take = 0
    ;   get_assoc(BT, Index, Take)
    ),
    get_assoc(BP, Index, Put).

goal_close(Scale, Beliefs, Goal, Term) :-
    scale_quality_index(Scale, Goal, J),
    maplist(belief_close(Scale, Goal, J), Beliefs, Ks),
    Term =.. [k|Ks].

belief_close(Scale, Goal, J, B, k(F, D)) :-
    (   goal_holds(Scale, B, Goal)
    ->  F = 0
    ;   F = 1
    ),
    B = pb(_, Main),
    scale_quality_index(Scale, Main, I),
    D is abs(I - J).

%   belief_options(+Kinds, +IdKs, +PosT, +W, +B, -Options): the ends a
%   column in belief B can reach, grouped as terms f(Fail, Dist,
%   NeedTake, NeedPut, Pos, High, Low, Up, Down, LastTake, LastPut).  A group is the
%   beliefs of one closeness Fail-Dist, within one run of consecutive
%   positions, that B reaches with the same excess of takes over a
%   straight walk (a 1/2 tie entered from the wrong side needs an
%   overshoot: one take and one put more).  NeedTake and NeedPut are the
%   fewest takes and puts of a walk from B into the group (the walk with
%   the fewest takes to an end also has the fewest puts: their
%   difference is the change of position), Low..High the positions of
%   its beliefs, Pos B's position, Up the fewest puts from B to the top
%   belief and Down the fewest takes from the top belief into the group
%   (`inf` when there is no such walk); LastTake and LastPut the fewest
%   takes and puts of a walk into the group whose last letter is a put
%   (`inf` when there is none; at the top the last put may be absorbed).
%   Every end B reaches is in one group, and the bound of a group holds
%   for each of its ends.
belief_options(Kinds, IdKs, PosT, w(TakeW, PutW, TopId, PredT), B, Options) :-
    arg(B, PosT, PB),
    walk_into(PutW, B, [TopId], Up),
    arg(B, TakeW, Row),
    findall(f(F, D, NT, NP, PB, High, Low, Up, Down, NTp, NPp),
            ( member(k(F, D), Kinds),
              findall(P, ( member(E-k(F, D), IdKs), arg(E, PosT, P) ), Ps0),
              sort(Ps0, Ps),
              position_runs(Ps, Runs),
              member(Lo-Hi, Runs),
              findall(X-e(E, P, T),
                      ( member(E-k(F, D), IdKs),
                        arg(E, PosT, P),
                        P >= Lo, P =< Hi,
                        arg(E, Row, T),
                        T \== inf,
                        X is T - max(0, PB - P) ),
                      XEs0),
              keysort(XEs0, XEs),
              group_pairs_by_key(XEs, Groups),
              member(_-Es, Groups),
              end_group(Es, PB, NT, NP, Low, High),
              findall(E, member(e(E, _, _), Es), GroupIds),
              walk_into(TakeW, TopId, GroupIds, Down),
              last_put_figures(GroupIds, Row, PosT, PB, TopId, PredT,
                               NTp, NPp) ),
            Options).

%   last_put_figures(+Ends, +Row, +PosT, +PB, +TopId, +PredT, -NT, -NP):
%   the fewest takes and puts (as end_group/6 counts them) of a walk
%   from the belief of takes row Row into one of Ends whose last letter
%   is a put.
last_put_figures(Ends, Row, PosT, PB, TopId, PredT, NT, NP) :-
    findall(T-Q,
            ( member(E, Ends),
              arg(E, PosT, P),
              (   E =:= TopId
              ->  arg(E, Row, T)
              ;   arg(E, PredT, Preds),
                  member(B1, Preds),
                  arg(B1, Row, T)
              ),
              T \== inf,
              Q is T + P - PB ),
            Pairs),
    (   Pairs == []
    ->  NT = inf, NP = inf
    ;   pairs_keys_values(Pairs, Ts, Qs),
        min_list(Ts, NT),
        min_list(Qs, NP)
    ).

end_group(Es, PB, NT, NP, Low, High) :-
    findall(T, member(e(_, _, T), Es), Ts),
    min_list(Ts, NT),
    findall(Q, ( member(e(_, P, T), Es), Q is T + P - PB ), Qs),
    min_list(Qs, NP),
    findall(P, member(e(_, P, _), Es), Ps),
    min_list(Ps, Low),
    max_list(Ps, High).

position_runs([P|Ps], Runs) :-
    position_runs(Ps, P, P, Runs).

position_runs([], Low, High, [Low-High]).
position_runs([P|Ps], Low, High, Runs) :-
    (   P =:= High + 1
    ->  position_runs(Ps, Low, P, Runs)
    ;   Runs = [Low-High|Runs1],
        position_runs(Ps, P, P, Runs1)
    ).

%   walk_into(+Table, +From, +Set, -Cost): the least cost in Table from
%   belief From to a belief of Set (`inf` when none is reachable).
walk_into(Table, From, Set, Cost) :-
    arg(From, Table, Row),
    foldl(row_min(Row), Set, inf, Cost).

row_min(Row, I, C0, C) :-
    arg(I, Row, C1),
    (   C0 == inf -> C = C1
    ;   C1 == inf -> C = C0
    ;   C is min(C0, C1)
    ).

%   walk_table(+K, +TakeT, +PutT, +Letter, -Table): Table's argument From
%   is a term of arity K whose argument To is the fewest Letters (takes
%   or puts) on a walk of one column from belief From to To, `inf` when
%   To cannot be reached: a breadth-first search with 0/1 costs from
%   every belief.
walk_table(K, TakeT, PutT, Letter, Table) :-
    numlist(1, K, Ids),
    maplist(walk_row(K, TakeT, PutT, Letter), Ids, Rows),
    Table =.. [w|Rows].

walk_row(K, TakeT, PutT, Letter, From, Row) :-
    functor(Row, r, K),
    walk_levels([From], 0, TakeT, PutT, Letter, Row),
    Row =.. [r|Cs],
    maplist(unreached, Cs).

unreached(C) :-
    (   var(C)
    ->  C = inf
    ;   true
    ).

walk_levels([], _, _, _, _, _) :-
    !.
walk_levels(Front, C, TakeT, PutT, Letter, Row) :-
    walk_closure(Front, C, TakeT, PutT, Letter, Row, [], Next),
    C1 is C + 1,
    walk_levels(Next, C1, TakeT, PutT, Letter, Row).

%   Every belief reached from Front by free steps gets cost C; the
%   beliefs one costly step away are the next front.
walk_closure([], _, _, _, _, _, Next, Next).
walk_closure([I|Is], C, TakeT, PutT, Letter, Row, Next0, Next) :-
    arg(I, Row, Seen),
    (   nonvar(Seen)
    ->  walk_closure(Is, C, TakeT, PutT, Letter, Row, Next0, Next)
    ;   Seen = C,
        arg(I, TakeT, T),
        arg(I, PutT, P),
        (   Letter == takes
        ->  Free = [P],
            (   T > 0 -> Next1 = [T|Next0] ; Next1 = Next0 )
        ;   Next1 = [P|Next0],
            (   T > 0 -> Free = [T] ; Free = [] )
        ),
        append(Free, Is, Is1),
        walk_closure(Is1, C, TakeT, PutT, Letter, Row, Next1, Next)
    ).

%!  pair_context(+Context, +Goal:list(atom), ?Target, -PairContext) is det.
%
%   PairContext is ctx(N, Index, TakeT, PutT, Close, Codes-Base, Top,
%   Target, ColumnOptions) for the columns' goals: Close per column;
%   Codes: per column its goal's number times K+1, and Base the number of
%   such codes (for the key); Target = Fail-Dist, the closeness to reach
%   (may be bound later); ColumnOptions: per column its goal's Options.

pair_context(sc(_, Index, TakeT, PutT, Top, K, goals(Goals, Strong, CodeOptions)),
             Goal, Target, Ctx) :-
    length(Goal, N),
    length(Goals, NG),
    Base is NG * (K + 1),
    maplist(column_entry(Goals, K), Goal, Close, Codes, ColumnOptions),
    Ctx = ctx(N, Index, TakeT, PutT, Close, Codes-Base, Top, Target,
              ColumnOptions, Strong, CodeOptions).

column_entry(Goals, K, G, Close, Code, Options) :-
    memberchk(G-g(Number, Close, Options, _), Goals),
    Code is Number * (K + 1).

%!  on_target(+PairContext, +Ids) is semidet.
%
%   The columns' closeness is the target's.

on_target(Ctx, Ids) :-
    arg(8, Ctx, Target),
    ids_closeness(Ctx, Ids, Target).

%!  ids_closeness(+PairContext, +Ids, -FailDist) is det.

ids_closeness(Ctx, Ids, F-D) :-
    arg(5, Ctx, Close),
    add_close(Close, Ids, 0, F, 0, D).

add_close([], [], F, F, D, D).
add_close([Term|Terms], [Id|Ids], F0, F, D0, D) :-
    arg(Id, Term, k(F1, D1)),
    F2 is F0 + F1,
    D2 is D0 + D1,
    add_close(Terms, Ids, F2, F, D2, D).

%!  replay_ids(+PairContext, +Plan, +Ids0, -Ids) is semidet.
%
%   Ids after Plan from Ids0 (fails when a move is not possible).

replay_ids(_, [], Ids, Ids).
replay_ids(Ctx, [move(X, Y)|Ms], Ids0, Ids) :-
    moved_ids(Ctx, Ids0, X, Y, Ids1),
    replay_ids(Ctx, Ms, Ids1, Ids).

%!  moved_ids(+PairContext, +Ids, +X, +Y, -Ids1) is semidet.
%
%   Ids1 after move(X, Y); fails when column X cannot give.

moved_ids(Ctx, Ids0, X, Y, Ids) :-
    X =\= Y,
    arg(3, Ctx, TakeT),
    arg(4, Ctx, PutT),
    nth1(X, Ids0, BX),
    arg(BX, TakeT, TX),
    TX > 0,
    nth1(Y, Ids0, BY),
    arg(BY, PutT, PY),
    list_two_replaced(Ids0, X, TX, Y, PY, Ids).

%!  column_types(+PairContext, +Ids, -Types) is det.
%
%   Each column's code (goal and belief): columns of equal code are
%   interchangeable for the distance to the target.

column_types(Ctx, Ids, Types) :-
    arg(6, Ctx, Codes-_),
    add_codes(Codes, Ids, Types).

%!  state_key(+PairContext, +Ids, -Key) is det.
%
%   The target's closeness and the multiset of the columns' codes, as
%   one integer (its digits in base Base: the closeness, then the sorted
%   codes): a key is only compared with keys of as many columns.

state_key(Ctx, Ids, Key) :-
    arg(6, Ctx, Codes-Base),
    arg(8, Ctx, F-D),
    add_codes(Codes, Ids, Cs),
    msort(Cs, Sorted),
    Key0 is F * 100000 + D + 1,
    key_digits(Sorted, Base, Key0, Key).

add_codes([], [], []).
add_codes([C|Cs], [I|Is], [T|Ts]) :-
    T is C + I,
    add_codes(Cs, Is, Ts).

key_digits([], _, Key, Key).
key_digits([C|Cs], Base, K0, Key) :-
    K1 is K0 * Base + C,
    key_digits(Cs, Base, K1, Key).

zero_failing(f(0, _, _, _, _, _, _, _, _, _, _)).

%   merged_options(+Options, -Merged): per closeness Fail-Dist of the
%   options one option with the least takes, puts and low position of
%   those (the tables keep only these least figures, so they are the
%   same from Merged, with fewer entries to combine).
merged_options(Options, Merged) :-
    findall((F-D)-m(T, P, L),
            member(f(F, D, T, P, _, _, L, _, _, _, _), Options),
            Pairs0),
    keysort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    maplist(merged_group, Groups, Merged).

merged_group((F-D)-[M0|Ms], f(F, D, T, P, 0, 0, L, 0, 0, 0, 0)) :-
    foldl(least_figures, Ms, M0, m(T, P, L)).

least_figures(m(T1, P1, L1), m(T0, P0, L0), m(T, P, L)) :-
    T is min(T0, T1),
    P is min(P0, P1),
    L is min(L0, L1).

%!  strong_lower(+PairContext, +Ids, +Memo, -H) is det.
%!  strong_lower(+PairContext, +Ids, +Moved, +Memo, -H) is det.
%
%   H bounds the moves from Ids to the target by the knapsack bound of
%   qgolog_blocks_plan_bound (qgolog_blocks_lexical_knapsack:
%   knapsack_lower/7, its folds kept in the trie Memo): `inf` when that
%   bound proves the target out of reach, 0 when it tells nothing or Ids
%   is on the target.  Moved = X-Y is the move that led to Ids (`none`:
%   not known): the columns other than X and Y are folded first, in the
%   standard order of their codes, then X's and Y's, so that situations
%   one move from one situation share the folds of their other columns.

strong_lower(Ctx, Ids, Memo, H) :-
    strong_lower(Ctx, Ids, none, Memo, H).

strong_lower(Ctx, Ids, Moved, Memo, H) :-
    Ctx = ctx(_, _, _, _, _, Codes-_, Top, Target, _, Strongs, _),
    (   (   Strongs == none
        ;   on_target(Ctx, Ids)
        )
    ->  H = 0
    ;   add_codes(Codes, Ids, Cs),
        fold_order(Moved, Cs, Ordered),
        Strongs = strong(_, Plain),
        knapsack_lower(Plain, Top, Target, Ordered, Ids, Memo, H)
    ).

%   fold_order(+Moved, +Codes, -Ordered): the codes in standard order
%   (Moved `none`), or the unmoved ones (unmoved_codes/3), then X's and
%   Y's of Moved = X-Y; in both the greatest code last, since the
%   knapsack's last column is taken per choice (its bound depends on
%   which column is last: the same as in standard order).
fold_order(none, Cs, Sorted) :-
    msort(Cs, Sorted).
fold_order(X-Y, Cs, Ordered) :-
    unmoved_codes(X-Y, Cs, Unmoved),
    msort(Unmoved, Sorted),
    nth1(X, Cs, CX),
    nth1(Y, Cs, CY),
    (   append(Rest, [Max], Sorted),
        Max @>= CX,
        Max @>= CY
    ->  append(Rest, [CX, CY, Max], Ordered)
    ;   CX @> CY
    ->  append(Sorted, [CY, CX], Ordered)
    ;   append(Sorted, [CX, CY], Ordered)
    ).

%!  unmoved_codes(+Moved, +Codes:list, -Rest:list) is det.
%
%   Rest are the codes of Codes but those of the columns X and Y of
%   Moved = X-Y, in the columns' order.

unmoved_codes(X-Y, Cs, Rest) :-
    other_codes(Cs, 1, X, Y, Rest).

other_codes([], _, _, _, []).
other_codes([C|Cs], I, X, Y, Rest) :-
    I1 is I + 1,
    (   ( I =:= X ; I =:= Y )
    ->  other_codes(Cs, I1, X, Y, Rest)
    ;   Rest = [C|Rest1],
        other_codes(Cs, I1, X, Y, Rest1)
    ).

%!  strong_best(+PairContext, +Which, +Ids, +Memo, -Best) is det.
%
%   Best is the knapsack's least k(F, D, L)-Destroying for the target of
%   PairContext (knapsack_best/7; `none` when none is no worse); Which
%   is `last_put` to count the last move's put too (a slower knapsack,
%   of twice the cells), `plain` not to.

strong_best(Ctx, Which, Ids, Memo, Best) :-
    Ctx = ctx(_, _, _, _, _, Codes-_, Top, Target, _, strong(Last, Plain), _),
    add_codes(Codes, Ids, Cs),
    msort(Cs, Sorted),
    (   Which == last_put
    ->  Strong = Last
    ;   Strong = Plain
    ),
    knapsack_best(Strong, Top, Target, Sorted, Ids, Memo, Best).

%!  without_knapsack(+PairContext0, -PairContext) is det.
%
%   PairContext0 without the knapsack bound (strong_lower/4 tells
%   nothing in PairContext).

without_knapsack(Ctx0, Ctx) :-
    Ctx0 = ctx(N, Index, TakeT, PutT, Close, CodesBase, Top, Target, Options,
               _, CodeOptions),
    Ctx = ctx(N, Index, TakeT, PutT, Close, CodesBase, Top, Target, Options,
              none, CodeOptions).
