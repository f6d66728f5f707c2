:- module(qgolog_blocks_lexical_knapsack,
          [ knapsack_tables/7,          % +K, +TakeT, +PutT, +PosT, +TakeW, +PutW, -Tables
            goal_knapsack/4,            % +Tables, +TopId, +Close, -Entries
            knapsack_lower/7,           % +Strong, +Top, +Target, +Sorted, +Ids, +Memo, -H
            knapsack_best/7             % +Strong, +Top, +Target, +Sorted, +Ids, +Memo, -Best
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The knapsack bound of every plan, tabulated for the lexical search

qgolog_blocks_plan_bound bounds the closeness and length of every plan
by a knapsack over the columns' ends (its module header): per sum of
the columns' changes of position (zero, or negative down to the floor
of destroyed blocks), the best closeness and, for it, the least sum of
takes, of puts minus changes, the longest word and, when blocks are
destroyed, the absorbed puts plus the fewest letters of a word through
the top.  The lexical search's own bound (qgolog_blocks_lexical_bound)
is cheaper but groups ends, and where blocks must be destroyed at the
top of a column it is often one move short, which makes the search
prove whole subtrees one move too deep.  This module gives the same
knapsack bound as plan_bound for any situation of the search, from
tables computed once per scale: per goal quality and belief, the ends
the column can reach, one per change of position (the best closeness
for it, each measure's least value).  A situation's bound is then one
fold over its columns, keeping only partial closenesses no worse than
the target's; in the last column the length is taken per choice.

One measure more than plan_bound's couples the takes with the way
through the top.  When K blocks are destroyed, the column c at the top
at the last absorbed put has L >= K + A_c (A: the fewest non-absorbed
letters of a word through the top), and it comes down from the top
belief to its end E_c, so it takes at least max(T_c, TD_c) blocks (TD:
the fewest takes of a walk from the top belief to E_c, at least Top
minus E_c's position, more where a tie is entered from the wrong side)
and the plan at least sum(T) + Z_c, Z_c = max(0, TD_c - T_c).  So
2L >= K + sum(T) + B_c with B = A + Z per end, and with B the least
over the columns (and over a cell's choices, like A), L >= ceil((K +
sum(T) + B) / 2).  Where plan_bound takes A from one column and the
takes from another's short word, this is often one move more: e.g.
[large, medium, zero, medium, large] -> [zero, zero, small, small, zero]
after move(1,4), 30 (exact) where the four measures give 29, and the
search expands 30 situations instead of 90.

Every plan's last move puts a block on some column, so each end comes
twice: the best of all the column's words (flag 0) and the best of its
words whose last letter is a put (flag 1), and a choice counts only
with some end of flag 1 (the tables of lexical_context keep a second,
plain copy where every end counts as flag 1).  An end or cell of flag
0 that the one of flag 1 of the same change dominates is left out.
The bound so holds for every plan of one move or more; the caller
handles a situation already on its target.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

%!  knapsack_tables(+K:integer, +TakeT, +PutT, +PosT, +TakeW, +PutW,
%!                  -Tables) is det.
%
%   Tables = kt(K, PosT, TakeW, PutW, LenW, LowT, PutT): besides the
%   transitions' walk tables TakeW and PutW (fewest takes, fewest puts
%   from belief to belief), LenW the fewest letters, LowT per belief its
%   lowest reachable position, and PutT the beliefs after a put.

knapsack_tables(K, TakeT, PutT, PosT, TakeW, PutW,
                kt(K, PosT, TakeW, PutW, LenW, LowT, PutT)) :-
    numlist(1, K, Ids),
    maplist(length_row(K, TakeT, PutT), Ids, Rows),
    LenW =.. [w|Rows],
    maplist(lowest_reachable(TakeW, PosT, K), Ids, Lows),
    LowT =.. [l|Lows].

length_row(K, TakeT, PutT, From, Row) :-
    functor(Row, r, K),
    nb_setarg(From, Row, 0),
    bfs_levels([From], 1, TakeT, PutT, Row),
    Row =.. [r|Cs],
    maplist(unset_inf, Cs).

unset_inf(C) :-
    (   var(C)
    ->  C = inf
    ;   true
    ).

bfs_levels([], _, _, _, _) :-
    !.
bfs_levels(Front, C, TakeT, PutT, Row) :-
    foldl(bfs_step(C, TakeT, PutT, Row), Front, [], Next),
    C1 is C + 1,
    bfs_levels(Next, C1, TakeT, PutT, Row).

bfs_step(C, TakeT, PutT, Row, I, Next0, Next) :-
    arg(I, TakeT, T),
    arg(I, PutT, P),
    (   T > 0
    ->  visit(T, C, Row, Next0, Next1)
    ;   Next1 = Next0
    ),
    visit(P, C, Row, Next1, Next).

visit(J, C, Row, Next0, Next) :-
    arg(J, Row, Seen),
    (   var(Seen)
    ->  Seen = C,
        Next = [J|Next0]
    ;   Next = Next0
    ).

lowest_reachable(TakeW, PosT, K, B, Low) :-
    arg(B, TakeW, Row),
    numlist(1, K, Ends),
    foldl(lower_end(Row, PosT), Ends, inf, Low).

lower_end(Row, PosT, E, L0, L) :-
    arg(E, Row, T),
    (   T == inf
    ->  L = L0
    ;   arg(E, PosT, P),
        (   L0 == inf
        ->  L = P
        ;   L is min(L0, P)
        )
    ).

%!  goal_knapsack(+Tables, +TopId:integer, +Close, -Entries) is det.
%
%   Entries is a term of arity K: per belief, the list of its ends for
%   the goal of Close (a term of k(Fail, Dist) per belief), one per
%   change of position Dl, as e(Dl, F, D, Takes, PutsMinusChange,
%   Letters, ViaTop, ViaTopTakes, Flag) with the best closeness F-D of
%   the ends of that change and, for it, each measure's least value
%   (ViaTop: the fewest non-absorbed letters of a word that visits the
%   top and ends there, 1000000 when none does; ViaTopTakes: ViaTop plus
%   the takes from the top down to the end beyond Takes, the B of the
%   module header; Flag 1 for the words whose last letter is a put).

goal_knapsack(Kt, TopId, Close, Entries) :-
    Kt = kt(K, PosT, _, _, LenW, _, PutT),
    numlist(1, K, Ids),
    arg(TopId, PosT, Top),
    arg(TopId, LenW, TopRow),
    maplist(put_predecessors(K, PutT), Ids, Preds),
    PredT =.. [p|Preds],
    maplist(belief_ends(Kt, Top, TopId, TopRow, PredT, Close), Ids, Lists),
    Entries =.. [e|Lists].

%   The beliefs other than E after which a put gives E.
put_predecessors(K, PutT, E, Preds) :-
    findall(B, ( between(1, K, B), B =\= E, arg(B, PutT, E) ), Preds).

%   A belief's ends, per change of position: the best of all its words
%   (e(..., 0)) and the best of its words whose last letter is a put
%   (e(..., 1)).  At the top a last put may be absorbed, so there both
%   are the same.
belief_ends(Kt, Top, TopId, TopRow, PredT, Close, B, Ends) :-
    Kt = kt(K, PosT, TakeW, PutW, LenW, _, _),
    arg(B, PosT, P0),
    arg(B, TakeW, TRow),
    arg(B, PutW, PRow),
    arg(B, LenW, LRow),
    arg(TopId, TakeW, TopTakes),
    numlist(1, K, All),
    findall((Dl-Flag)-m(F, D, T, X, W, A, V),
            ( member(E, All),
              arg(E, PosT, PE),
              Dl is PE - P0,
              arg(E, Close, k(F, D)),
              (   Flag = 0,
                  end_measures(E, TRow, PRow, LRow, TopRow, T, P, W, Down0)
              ;   Flag = 1,
                  (   E =:= TopId
                  ->  end_measures(E, TRow, PRow, LRow, TopRow, T, P, W, Down0)
                  ;   arg(E, PredT, Preds),
                      last_put_measures(Preds, TRow, PRow, LRow, TopRow,
                                        T, P, W, Down0)
                  )
              ),
              X is P - Dl,
              (   Down0 == inf
              ->  A = 1000000,
                  V = 1000000
              ;   A is Top - P0 + Down0,
                  arg(E, TopTakes, TD),
                  V is A + max(0, TD - T)
              )
            ),
            Pairs0),
    keysort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    maplist(best_end, Groups, Ends0),
    undominated_ends(Ends0, Ends).

%   undominated_ends(+Ends0, -Ends): without an end of flag 0 when the
%   end of flag 1 of the same change is no worse in closeness and in
%   every measure (it then does all the other does, and ends with a
%   put); Ends0 is sorted by change, flag 0 first.
undominated_ends([], []).
undominated_ends([E0|Es0], Es) :-
    (   Es0 = [E1|_],
        E0 = e(Dl, F0, D0, T0, X0, W0, A0, B0, 0),
        E1 = e(Dl, F1, D1, T1, X1, W1, A1, B1, 1),
        dominates(v(F1, D1, T1, X1, W1, A1, B1), v(F0, D0, T0, X0, W0, A0, B0))
    ->  undominated_ends(Es0, Es)
    ;   Es = [E0|Es1],
        undominated_ends(Es0, Es1)
    ).

%   dominates(+V1, +V0): V1 is no worse than V0 in closeness (standard
%   order, which adding the same closeness keeps) and in each measure
%   (less is better for all of them).
dominates(v(F1, D1, T1, X1, W1, A1, B1), v(F0, D0, T0, X0, W0, A0, B0)) :-
    F1-D1 @=< F0-D0,
    T1 =< T0,
    X1 =< X0,
    W1 =< W0,
    A1 =< A0,
    B1 =< B0.

end_measures(E, TRow, PRow, LRow, TopRow, T, P, W, Down) :-
    arg(E, TRow, T),
    T \== inf,
    arg(E, PRow, P),
    arg(E, LRow, W),
    arg(E, TopRow, Down).

%   The least measures of words that end with a put from one of Preds.
last_put_measures(Preds, TRow, PRow, LRow, TopRow, T, P, W, Down) :-
    findall(m(T1, P1, W1, D1),
            ( member(B, Preds),
              end_measures(B, TRow, PRow, LRow, TopRow, T1, P0, W0, D0),
              P1 is P0 + 1,
              W1 is W0 + 1,
              (   D0 == inf
              ->  D1 = inf
              ;   D1 is D0 + 1
              ) ),
            [M0|Ms]),
    foldl(least_put_measures, Ms, M0, m(T, P, W, Down)).

least_put_measures(m(T1, P1, W1, D1), m(T0, P0, W0, D0), m(T, P, W, D)) :-
    T is min(T0, T1),
    P is min(P0, P1),
    W is min(W0, W1),
    (   D0 == inf
    ->  D = D1
    ;   D1 == inf
    ->  D = D0
    ;   D is min(D0, D1)
    ).

best_end((Dl-Flag)-Ms, e(Dl, F, D, T, X, W, A, B, Flag)) :-
    maplist(closeness_of, Ms, Cs),
    min_member(F-D, Cs),
    foldl(best_measures(F, D), Ms, v(1000000, 1000000, 1000000, 1000000, 1000000),
          v(T, X, W, A, B)).

closeness_of(m(F, D, _, _, _, _, _), F-D).

best_measures(F, D, m(F1, D1, T1, X1, W1, A1, B1), v(T0, X0, W0, A0, B0),
              v(T, X, W, A, B)) :-
    (   F1 == F, D1 == D
    ->  T is min(T0, T1), X is min(X0, X1),
        W is min(W0, W1), A is min(A0, A1), B is min(B0, B1)
    ;   v(T, X, W, A, B) = v(T0, X0, W0, A0, B0)
    ).

%!  knapsack_lower(+Strong, +Top:integer, +Target, +Sorted:list, +Ids:list,
%!                 +Memo, -H) is det.
%
%   H bounds the moves from the situation Ids to the closeness Target =
%   Fail-Dist, where Sorted are the situation's column codes (goal and
%   belief) in standard order and Strong = s(CodeEnds, Tables, Tag) with
%   CodeEnds a term whose argument Code holds that code's ends
%   (goal_knapsack/4; only choices with an end of flag 1, a last put,
%   count) and Tag a number that tells its folds from those of other
%   CodeEnds in Memo.  H is the least length of the knapsack over ends
%   of closeness Target, `inf` when every end of the knapsack is worse
%   than Target (no plan reaches it), and 0 when some end is better (the
%   knapsack tells nothing on Target's ends).  The folds over the first
%   columns of Sorted are kept in the trie Memo, under the target and
%   the codes folded, for every situation that starts with them.
%
%   Each of the bound's measures of a plan is at least the one of its
%   choice of ends in the knapsack (a cell merges choices by the least
%   of each measure), so in the last column the length is taken per
%   choice: the largest measure of each, then the least over them.

knapsack_lower(Strong, Top, FT-DT, Sorted, Ids, Memo, H) :-
    knapsack_best(Strong, Top, FT-DT, Sorted, Ids, Memo, Best),
    (   Best == none
    ->  H = inf
    ;   Best = k(F, D, L)-_,
        (   F-D == FT-DT
        ->  H = L
        ;   H = 0
        )
    ).

%!  knapsack_best(+Strong, +Top:integer, +Target, +Sorted:list, +Ids:list,
%!                +Memo, -Best) is det.
%
%   Best is the least k(F, D, L)-Destroying of the knapsack's choices of
%   ends (Destroying `true` when that choice's changes sum below zero:
%   blocks destroyed)
%   ends no worse than Target (as knapsack_lower/7), `none` when there
%   is none.  With Target = N-inf for N columns every choice counts, and
%   k(F, D, L) bounds the closeness and length of every plan from Ids,
%   as qgolog_blocks_plan_bound's plan_lower_bound/4 (at least as high).

knapsack_best(s(CodeEnds, kt(_, PosT, _, _, _, LowT, _), Tag), Top, FT-DT0,
              Sorted, Ids, Memo, Best) :-
    (   DT0 == inf
    ->  DT = 99999
    ;   DT = DT0
    ),
    split_last(Sorted, Prefix, Last),
    Key0 is (Tag * 1000 + FT) * 100000 + DT + 1,
    functor(CodeEnds, _, Base),
    prefix_cells(Prefix, CodeEnds, Base, FT, DT, Memo, Key0, Cells),
    floor_least(Top, PosT, LowT, Ids, Least),
    arg(Last, CodeEnds, Own),
    cells_by_sum(Cells, Low, BySum),
    last_ends(Own, BySum, Low, FT, DT, Least, none, Best).

last_ends([], _, _, _, _, _, Best, Best).
last_ends([End|Ends], BySum, Low, FT, DT, Least, Best0, Best) :-
    last_end(BySum, Low, FT, DT, Least, End, Best0, Best1),
    last_ends(Ends, BySum, Low, FT, DT, Least, Best1, Best).

split_last([C|Cs], Prefix, Last) :-
    split_last(Cs, C, Prefix, Last).

split_last([], Last, [], Last).
split_last([C|Cs], C0, [C0|Prefix], Last) :-
    split_last(Cs, C, Prefix, Last).

%   prefix_cells(+Codes, +CodeEnds, +Base, +FT, +DT, +Memo, +Key, -Cells):
%   the knapsack's cells after the columns of Codes (a prefix of the
%   sorted codes whose digits, after the target's, make Key).  The
%   longest prefix of Codes already in Memo is looked up first, and the
%   columns after it are folded onto its cells.
prefix_cells(Codes, CodeEnds, Base, FT, DT, Memo, Key0, Cells) :-
    prefix_keys(Codes, Base, Key0, [], Keyed),
    cached_prefix(Keyed, Memo, Cells0, Todo),
    fold_prefixes(Todo, CodeEnds, FT, DT, Memo, Cells0, Cells).

%   prefix_keys(+Codes, +Base, +Key0, +Acc, -Keyed): Code-Key for each
%   prefix (Key its digits), the longest first.
prefix_keys([], _, _, Keyed, Keyed).
prefix_keys([C|Cs], Base, Key0, Acc, Keyed) :-
    Key is Key0 * Base + C,
    prefix_keys(Cs, Base, Key, [C-Key|Acc], Keyed).

%   cached_prefix(+Keyed, +Memo, -Cells, -Todo): Cells of the longest
%   prefix in Memo (the empty prefix's when none is), and Todo the
%   Code-Key of the columns after it, in order.
cached_prefix(Keyed, Memo, Cells, Todo) :-
    cached_prefix(Keyed, Memo, [], Cells, Todo).

cached_prefix([], _, Todo, [c(0, 0)-v(0, 0, 0, 0, 0, 1000000, 1000000)], Todo).
cached_prefix([C-Key|Keyed], Memo, Todo0, Cells, Todo) :-
    (   trie_lookup(Memo, Key, Cells0)
    ->  Cells = Cells0,
        Todo = Todo0
    ;   cached_prefix(Keyed, Memo, [C-Key|Todo0], Cells, Todo)
    ).

fold_prefixes([], _, _, _, _, Cells, Cells).
fold_prefixes([C-Key|Todo], CodeEnds, FT, DT, Memo, Cells0, Cells) :-
    arg(C, CodeEnds, Own),
    column_fold(FT, DT, Own, Cells0, Cells1),
    trie_insert(Memo, Key, Cells1),
    fold_prefixes(Todo, CodeEnds, FT, DT, Memo, Cells1, Cells).

%   column_fold(+FT, +DT, +Own, +Cells0, -Cells): the cells after one more
%   column with ends Own, built in a term with a slot per sum and flag
%   (cells keep the best closeness and, for it, each measure's least
%   value), then listed in the order of c(S, Flag).
column_fold(FT, DT, Own, Cells0, Cells) :-
    Cells0 = [c(Low0, _)-_|_],
    last(Cells0, c(High0, _)-_),
    foldl(dl_range, Own, 1000000-(-1000000), DlLow-DlHigh),
    Low is Low0 + DlLow,
    Size is 2 * (High0 + DlHigh - Low + 1),
    functor(Slots, s, Size),
    fill_slots(Cells0, Own, FT, DT, Low, Slots),
    Slots =.. [_|Vs],
    slot_cells(Vs, 0, Low, Cells).

%   Every cell with every end no worse than the target with it: the ends
%   in order of closeness, so that each cell stops at the first end that
%   makes it worse (all later ones do).
fill_slots(Cells0, Own, FT, DT, Low, Slots) :-
    map_list_to_pairs(end_closeness, Own, Keyed),
    keysort(Keyed, Pairs),
    pairs_values(Pairs, Ends),
    fill_cells(Cells0, Ends, FT, DT, Low, Slots).

end_closeness(e(_, F, D, _, _, _, _, _, _), F-D).

fill_cells([], _, _, _, _, _).
fill_cells([c(S0, Flag0)-V0|Cells], Ends, FT, DT, Low, Slots) :-
    V0 = v(F0, D0, _, _, _, _, _),
    FR is FT - F0,
    DR is DT - D0,
    Base is 2 * (S0 - Low) + 1,
    cell_ends(Ends, FR, DR, Base, Flag0, V0, Slots),
    fill_cells(Cells, Ends, FT, DT, Low, Slots).

cell_ends([], _, _, _, _, _, _).
cell_ends([e(Dl, F1, D1, T1, X1, W1, A1, B1, Flag1)|Ends], FR, DR, Base, Flag0,
          V0, Slots) :-
    (   no_worse(F1, D1, FR, DR)
    ->  V0 = v(F0, D0, T0, X0, W0, A0, B0),
        F is F0 + F1,
        D is D0 + D1,
        I is Base + 2 * Dl + (Flag0 \/ Flag1),
        T is T0 + T1, X is X0 + X1,
        W is max(W0, W1), A is min(A0, A1), B is min(B0, B1),
        slot_best_update(Slots, I, v(F, D, T, X, W, A, B)),
        cell_ends(Ends, FR, DR, Base, Flag0, V0, Slots)
    ;   true
    ).

dl_range(e(Dl, _, _, _, _, _, _, _, _), L0-H0, L-H) :-
    L is min(L0, Dl),
    H is max(H0, Dl).


%   slot_best_update(+Slots, +I, +Cell): the cell in argument I of Slots
%   (unbound when empty) takes Cell = v(F, D, T, X, W, A, B): its
%   closeness when better, each measure's least value when the same,
%   nothing when worse (updated with nb_setarg/3).
slot_best_update(Slots, I, Cell) :-
    arg(I, Slots, Old),
    (   var(Old)
    ->  nb_setarg(I, Slots, Cell)
    ;   Cell = v(F, D, T, X, W, A, B),
        Old = v(F0, D0, T0, X0, W0, A0, B0),
        (   F-D @< F0-D0
        ->  nb_setarg(I, Slots, Cell)
        ;   F-D == F0-D0
        ->  T2 is min(T0, T), X2 is min(X0, X), W2 is min(W0, W),
            A2 is min(A0, A), B2 is min(B0, B),
            nb_setarg(I, Slots, v(F, D, T2, X2, W2, A2, B2))
        ;   true
        )
    ).

%   The slots of one sum come in pairs, flag 0 then flag 1; a cell of
%   flag 0 that the cell of flag 1 dominates is left out.
slot_cells([], _, _, []).
slot_cells([V0, V1|Vs], J, Low, Cells) :-
    S is Low + J // 2,
    J2 is J + 2,
    (   var(V1)
    ->  Cells1 = Cells2
    ;   Cells1 = [c(S, 1)-V1|Cells2]
    ),
    (   var(V0)
    ->  Cells = Cells1
    ;   nonvar(V1),
        dominates(V1, V0)
    ->  Cells = Cells1
    ;   Cells = [c(S, 0)-V0|Cells1]
    ),
    slot_cells(Vs, J2, Low, Cells2).

%   cells_by_sum(+Cells, -Low, -BySum): the cells (sorted by c(S, Flag))
%   as a term whose argument S - Low + 1 is the list of the cells of sum
%   S.
cells_by_sum(Cells, Low, BySum) :-
    Cells = [c(Low, _)-_|_],
    last(Cells, c(High, _)-_),
    Size is High - Low + 1,
    functor(BySum, s, Size),
    fill_sums(Cells, Low, BySum),
    BySum =.. [_|Args],
    maplist(unset_empty, Args).

fill_sums([], _, _).
fill_sums([Cell|Cells], Low, BySum) :-
    Cell = c(S, _)-_,
    same_sum_cells(Cells, S, Same, Rest),
    I is S - Low + 1,
    nb_setarg(I, BySum, [Cell|Same]),
    fill_sums(Rest, Low, BySum).

same_sum_cells([C|Cs], S, [C|Same], Rest) :-
    C = c(S1, _)-_,
    S1 == S,
    !,
    same_sum_cells(Cs, S, Same, Rest).
same_sum_cells(Cs, _, [], Cs).

unset_empty(A) :-
    (   var(A)
    ->  A = []
    ;   true
    ).

%   last_end(+BySum, +Low, +FT, +DT, +Least, +End, +Best0, -Best): the
%   best k(F, D, L) of the choices that add End of the last column to a
%   cell whose sum S0 makes a valid sum: 0, or from Least to -1.
last_end(BySum, Low, FT, DT, Least, End, Best0, Best) :-
    End = e(Dl, _, _, _, _, _, _, _, _),
    functor(BySum, _, Size),
    From is max(1, min(Least, 0) - Dl - Low + 1),
    To is min(Size, -Dl - Low + 1),
    last_sums(From, To, BySum, Low, End, FT, DT, Least, Best0, Best).

last_sums(I, To, BySum, Low, End, FT, DT, Least, Best0, Best) :-
    (   I > To
    ->  Best = Best0
    ;   arg(I, BySum, Cells),
        last_choices(Cells, End, FT, DT, Least, Best0, Best1),
        I1 is I + 1,
        last_sums(I1, To, BySum, Low, End, FT, DT, Least, Best1, Best)
    ).

last_choices([], _, _, _, _, Best, Best).
last_choices([Cell|Cells], End, FT, DT, Least, Best0, Best) :-
    last_choice(End, FT, DT, Least, Cell, Best0, Best1),
    last_choices(Cells, End, FT, DT, Least, Best1, Best).

%   A choice counts only when some column's word ends with a put: the
%   last move of a plan puts a block on some column.  (A situation on
%   the target is never bounded: its plan is empty.)
last_choice(e(Dl, F1, D1, T1, X1, W1, A1, B1, Flag1), FT, DT, Least,
            c(S0, Flag0)-v(F0, D0, T0, X0, W0, A0, B0), Best0, Best) :-
    F is F0 + F1,
    D is D0 + D1,
    S is S0 + Dl,
    (   Flag0 \/ Flag1 =:= 1,
        no_worse(F, D, FT, DT),
        (   S =:= 0
        ->  L is max(max(T0 + T1, X0 + X1), max(W0, W1)),
            Destroying = false
        ;   S < 0,
            S >= Least,
            T is T0 + T1,
            L is max(max(T, X0 + X1),
                     max(max(W0, W1),
                         max(min(A0, A1) - S, (min(B0, B1) - S + T + 1) // 2))),
            Destroying = true
        )
    ->  better(k(F, D, L)-Destroying, Best0, Best)
    ;   Best = Best0
    ).

no_worse(F, D, FT, DT) :-
    (   F < FT
    ->  true
    ;   F =:= FT,
        D =< DT
    ).

%   The floor of the sum of changes when blocks are destroyed
%   (qgolog_blocks_plan_bound:absorbing_floor/4).
floor_least(Top, PosT, LowT, Ids, Least) :-
    foldl(low_sum(PosT, LowT), Ids, 0-0-0, Sum0-SumLow-MaxLow),
    Least is Top + SumLow - MaxLow - Sum0.

low_sum(PosT, LowT, Id, S0-L0-M0, S-L-M) :-
    arg(Id, PosT, P),
    arg(Id, LowT, Low),
    S is S0 + P,
    L is L0 + Low,
    M is max(M0, Low).

better(K, none, K) :-
    !.
better(K-B, K0-B0, K1) :-
    (   K @< K0
    ->  K1 = K-B
    ;   K1 = K0-B0
    ).
