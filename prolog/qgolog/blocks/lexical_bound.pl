:- module(qgolog_blocks_lexical_bound,
          [ within_budget/3,            % +PairContext, +Ids, +R
            within_budget/4,            % +PairContext, +Memo, +Ids, +R
            within_budget/5,            % +PairContext, +Memo, +Ids, +Moved, +R
            state_lower/3,              % +PairContext, +Ids, -H
            state_lower/4,              % +PairContext, +Memo, +Ids, -H
            single_way/3,               % +PairContext, +Ids, -Way
            child_excluded/6,           % +PairContext, +Way, +X, +Y, +Ids1, +R
            takes_excluded/5            % +PairContext, +Memo, +Others, +CodeX1, +R
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The lexical search's bound over the ways to split the target

A lower bound on the moves from a situation of the lexical search
(qgolog_blocks_lexical) to its target closeness, from the columns'
options of qgolog_blocks_lexical_context: the least, over the ways to
make the target's closeness from one option per column, of a bound for
reaching those options (the sums of needed takes and puts, the blocks
that must be destroyed at the top and the column that absorbs last; the
module header of qgolog_blocks_lexical_context).  The ways are searched
depth first, pruned by the least and greatest figures of the columns
after (cheap to build) or by tables of what they can make for each
exact closeness (kept in a trie per target and multiset of the columns
covered).  The memoised versions also count the put of the last move,
which every plan has.  When the target is the goal and each column has
one option, the bound of a situation one move away is updated in
constant time (single_way/3, child_excluded/6).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(qgolog/blocks/lexical_context)).
:- use_module(library(qgolog/blocks/belief_table), [list_two_replaced/6]).

%!  within_budget(+PairContext, +Ids, +R) is semidet.
%
%   Some way to make the target's closeness from per-column outcomes
%   has a bound of at most R.  The ways are tried depth first over the
%   columns, dropping a partial one as soon as its needed takes or puts
%   exceed R; the first way within R ends the test.

within_budget(Ctx, Ids, R) :-
    Ctx = ctx(N, _, _, _, _, _, Top, F-D, ColumnOptions, _, _),
    column_ways(N, ColumnOptions, Ids, F-D, R, Sums, Cs),
    sums_lower(Top, Sums, Cs, H),
    H =< R,
    !.

%   The ways of at most R takes and R puts, pruned by closeness tables
%   (column_options/6) from 8 columns on, by the columns' least and
%   greatest figures (column_figures/6, cheaper to build) below.
column_ways(N, ColumnOptions, Ids, F-D, R, Sums, Cs) :-
    (   N >= 8
    ->  column_options(ColumnOptions, Ids, F-D, Lists, Sufs, S),
        Stride is D + 1,
        outcome_way(Lists, Sufs, Stride, F, D, R, S, 0, 0, 0, 0, Sums, Cs)
    ;   column_figures(ColumnOptions, Ids, F-D, Lists, Sufs, S),
        figure_way(Lists, Sufs, F, D, R, S, 0, 0, 0, 0, Sums, Cs)
    ).

%!  within_budget(+PairContext, +Memo, +Ids, +R) is semidet.
%!  state_lower(+PairContext, +Memo, +Ids, -H) is det.
%
%   As within_budget/3 and state_lower/3, over the columns in their
%   order, pruned by closeness tables (column_options/6) kept in the
%   trie Memo under the target and the codes of the columns they cover:
%   situations that share their last columns share the tables.

within_budget(Ctx, Memo, Ids, R) :-
    within_budget(Ctx, Memo, Ids, none, R).

%!  within_budget(+PairContext, +Memo, +Ids, +Moved, +R) is semidet.
%
%   As within_budget/4 for the situation Ids after the move Moved = X-Y
%   (`none`: not known): the ways then take X and Y first (the first
%   needs no table), then the other columns in their order, whose tables
%   the situations one move from one situation share.

within_budget(Ctx, Memo, Ids, Moved, R) :-
    Ctx = ctx(N, _, _, _, _, _, Top, F-_, _, _, _),
    (   N < 8,
        F =:= 0,
        quick_inferences(Limit),
        call_with_inference_limit(within_budget(Ctx, Ids, R), Limit, Result),
        !,
        Result \== inference_limit_exceeded
    ->  true
    ;   memo_ways(Ctx, Memo, Ids, Moved, R, Sums, Cs),
        put_last_lower(Top, Sums, Cs, H),
        H =< R,
        !
    ).

%   Below 8 columns the ways of within_budget/3 (their figures are cheap
%   to build, and a way within the budget is mostly found early) may
%   take this many inferences before the closeness tables decide.
quick_inferences(3000).

state_lower(Ctx, Memo, Ids, H) :-
    Ctx = ctx(_, _, _, _, _, _, Top, _, _, _, _),
    (   on_target(Ctx, Ids)
    ->  H = 0
    ;   aggregate_all(min(H1),
                      ( memo_ways(Ctx, Memo, Ids, none, inf, Sums, Cs),
                        put_last_lower(Top, Sums, Cs, H1),
                        H1 \== inf
                      ),
                      H2)
    ->  H = H2
    ;   H = inf
    ).

memo_ways(Ctx, Memo, Ids, Moved, R, Sums, Cs) :-
    Ctx = ctx(_, _, _, _, _, _-Base, _, F-D, _, _, CodeOptions),
    column_types(Ctx, Ids, Cs0),
    moved_order(Moved, Cs0, Sorted),
    (   F =:= 0
    ->  Which = 2
    ;   Which = 1
    ),
    code_lists(Sorted, CodeOptions, Which, Lists, Merged, 0, S),
    Key0 is F * 100000 + D + 1,
    (   Sorted = [_, _|Rest],
        Merged = [_, _|MergedRest]
    ->  memo_suffixes(Rest, MergedRest, F, D, Base, Memo, Key0, After, Sufs1, _),
        Sufs = [free, After|Sufs1]
    ;   empty_table(F, D, Empty),
        Sufs = [Empty]
    ),
    Stride is D + 1,
    outcome_way(Lists, Sufs, Stride, F, D, R, S, 0, 0, 0, 0, Sums, Cs).

%   moved_order(+Moved, +Codes, -Ordered): the codes of the columns X and
%   Y of Moved = X-Y first, then the others in the columns' order, or in
%   its reverse when X and Y are nearer the last column than the first
%   (all in the columns' order when Moved is `none`).  A suffix table
%   beyond the moved pair is shared by every sibling whose pair lies
%   before it, so the tables to build are those between the near end
%   and the pair.
moved_order(none, Cs, Cs).
moved_order(X-Y, Cs, [CX, CY|Rest]) :-
    nth1(X, Cs, CX),
    nth1(Y, Cs, CY),
    unmoved_codes(X-Y, Cs, Rest0),
    length(Cs, N),
    (   X + Y =< N + 1
    ->  Rest = Rest0
    ;   reverse(Rest0, Rest)
    ).

%   code_lists(+Codes, +CodeOptions, +Which, -Lists, -Merged, +S0, -S):
%   per column its options (Which: 1 all, 2 those where the goal test
%   holds), and the same merged per closeness (merged_options/2), for
%   the tables; S0 + the columns' positions is S.
code_lists([], _, _, [], [], S, S).
code_lists([C|Cs], CodeOptions, Which, [List|Lists], [Merged|Mergeds], S0, S) :-
    arg(C, CodeOptions, Entry),
    arg(Which, Entry, List),
    List \== [],
    arg(3, Entry, P),
    merged_entry(Which, Entry, Merged),
    S1 is S0 + P,
    code_lists(Cs, CodeOptions, Which, Lists, Mergeds, S1, S).

merged_entry(1, Entry, Merged) :-
    arg(7, Entry, Merged).
merged_entry(2, Entry, Merged) :-
    arg(8, Entry, Merged).

%   memo_suffixes(+Codes, +Lists, +F, +D, +Base, +Memo, +Key0, -Here,
%                 -Sufs, -Key): suffix_tables/5, each table kept in Memo
%   under Key0 and the codes of the columns it covers (Key).
memo_suffixes([], [], F, D, _, _, Key0, Empty, [], Key0) :-
    empty_table(F, D, Empty).
memo_suffixes([C|Cs], [List|Lists], F, D, Base, Memo, Key0, Here,
              [After|Sufs], Key) :-
    memo_suffixes(Cs, Lists, F, D, Base, Memo, Key0, After, Sufs, Key1),
    Key is Key1 * Base + C,
    (   trie_lookup(Memo, Key, Here0)
    ->  Here = Here0
    ;   combined_table(List, After, F, D, Here),
        trie_insert(Memo, Key, Here)
    ).

%!  single_way(+PairContext, +Ids, -Way) is semidet.
%
%   When the target is the goal (closeness 0-0) and each column has
%   only one option in which its goal test holds, there is only one way
%   to split the target, Way = way(Options, Sums); then the bound of a
%   situation one move away is computed from Way in constant time
%   (child_excluded/6).

single_way(Ctx, Ids, way(Cs, Sums)) :-
    Ctx = ctx(_, _, _, _, _, _, _, 0-0, ColumnOptions, _, _),
    single_options(ColumnOptions, Ids, Cs, f(0, 0, 0, 0, 0), Sums).

single_options([], [], [], Sums, Sums).
single_options([Os|Oss], [Id|Ids], [C|Cs], Sums0, Sums) :-
    arg(Id, Os, Entry),
    arg(4, Entry, C),
    C = f(_, _, _, _, _, _, _, _, _, _, _),
    add_option(C, Sums0, Sums1),
    single_options(Oss, Ids, Cs, Sums1, Sums).

add_option(f(_, _, NT1, NP1, P1, H1, L1, _, _, _, _), f(NT0, NP0, S0, SH0, SL0),
           f(NT, NP, S, SH, SL)) :-
    NT is NT0 + NT1,
    NP is NP0 + NP1,
    S is S0 + P1,
    SH is SH0 + H1,
    SL is SL0 + L1.

sub_option(f(_, _, NT1, NP1, P1, H1, L1, _, _, _, _), f(NT0, NP0, S0, SH0, SL0),
           f(NT, NP, S, SH, SL)) :-
    NT is NT0 - NT1,
    NP is NP0 - NP1,
    S is S0 - P1,
    SH is SH0 - H1,
    SL is SL0 - L1.

%!  child_excluded(+PairContext, +Way, +X, +Y, +Ids1, +R) is semidet.
%
%   The situation Ids1, after move(X, Y) from a situation of single way
%   Way (single_way/3), is proven more than R moves from the target: a
%   moved column has no option where its goal holds, or the bound of the
%   one way is above R.  Fails when not proven (a moved column has
%   several options: the full bound decides).

child_excluded(Ctx, way(Cs, Sums0), X, Y, Ids1, R) :-
    arg(9, Ctx, ColumnOptions),
    arg(7, Ctx, Top),
    nth1(X, ColumnOptions, OsX),
    nth1(X, Ids1, IdX),
    arg(IdX, OsX, EX),
    arg(4, EX, CX),
    nth1(Y, ColumnOptions, OsY),
    nth1(Y, Ids1, IdY),
    arg(IdY, OsY, EY),
    arg(4, EY, CY),
    (   ( CX == none ; CY == none )
    ->  true
    ;   CX \== many,
        CY \== many,
        nth1(X, Cs, OldX),
        nth1(Y, Cs, OldY),
        sub_option(OldX, Sums0, Sums1),
        sub_option(OldY, Sums1, Sums2),
        add_option(CX, Sums2, Sums3),
        add_option(CY, Sums3, Sums),
        (   Sums = f(NT, _, _, _, _),
            NT > R                      % sums_lower/4 is never below NT
        ->  true
        ;   list_two_replaced(Cs, X, CX, Y, CY, Cs1),
            \+ ( sums_lower(Top, Sums, Cs1, H), H =< R )
        )
    ).

%!  takes_excluded(+PairContext, +Memo, +Others:list, +CodeX1, +R) is semidet.
%
%   Every situation after a move out of a column X is proven more than R
%   moves from the target, whatever column Y receives the block: Others
%   are the codes of the columns but X (in their order), CodeX1 the code
%   of X after the take.  A way of such a situation has one of X's
%   options after the take, one of Y's after the put, and the others';
%   every end Y reaches after a put it reaches now with no more takes
%   and one put more, so the table of Others (Y as it is now) bounds the
%   table of Y after the put and the rest from below, but for one put.
%   The same holds per column for the columns' merged options (per
%   closeness the least takes, puts and low end of its options, from
%   which the tables are built): each way of a situation after such a
%   move is met, column by column, by merged options of the columns as
%   they are now with at most its takes, one put more in all, and no
%   higher low ends, whose positions sum to at most theirs now plus
%   one.  The test fails when some such choice of merged options, X's
%   after the take first, passes the ways' pruning all the way (takes
%   within R, puts within R + 1, low ends within the positions).

takes_excluded(Ctx, Memo, Others, CodeX1, R) :-
    Ctx = ctx(_, _, _, _, _, _-Base, _, F-D, _, _, CodeOptions),
    (   F =:= 0
    ->  Which = 2
    ;   Which = 1
    ),
    arg(CodeX1, CodeOptions, EntryX),
    merged_entry(Which, EntryX, OptionsX),
    (   OptionsX == []
    ->  true
    ;   code_lists(Others, CodeOptions, Which, _, Merged, 0, S0)
    ->  Key0 is F * 100000 + D + 1,
        memo_suffixes(Others, Merged, F, D, Base, Memo, Key0, Table, Sufs, _),
        Stride is D + 1,
        arg(3, EntryX, PX),
        S is S0 + PX + 1,
        \+ outcome_way([OptionsX|Merged], [Table|Sufs], Stride, F, D, R, S,
                        0, -1, 0, 0, _, _)
    ;   true
    ).

%!  state_lower(+PairContext, +Ids, -H) is det.
%
%   H is the least bound over all the ways, `inf` when there is none
%   (the target cannot be reached).

state_lower(Ctx, Ids, H) :-
    Ctx = ctx(N, _, _, _, _, _, Top, F-D, ColumnOptions, _, _),
    (   aggregate_all(min(H1),
                      ( column_ways(N, ColumnOptions, Ids, F-D, inf, Sums, Cs),
                        sums_lower(Top, Sums, Cs, H1),
                        H1 \== inf
                      ),
                      H2)
    ->  H0 = H2
    ;   H0 = none
    ),
    (   number(H0)
    ->  H = H0
    ;   H = inf
    ).

%   column_options(+ColumnOptions, +Ids, +F-D, -Lists, -Sufs, -S): each
%   column's options in its belief, the sum S of the columns' positions,
%   and per column a table of what the columns after it can make: for
%   each closeness Fail-Dist (up to the target's) that some choice of
%   their options has exactly, the least takes, puts and low end
%   positions of such a choice, m(Takes, Puts, Low) in the table's cell
%   Fail * (Dist0 + 1) + Dist + 1 for the target Fail0-Dist0 (unbound
%   when no choice makes it).  Fails
%   when no choice makes the target's closeness.
column_options(ColumnOptions, Ids, F-D, Lists, Sufs, S) :-
    (   F =:= 0
    ->  Which = 2                       % the goal is the target: its options
    ;   Which = 1
    ),
    column_entries(ColumnOptions, Ids, Which, Lists, 0, S),
    suffix_tables(Lists, F, D, First, Sufs),
    functor(First, _, Size),
    arg(Size, First, Cell),
    nonvar(Cell).

column_entries([], [], _, [], S, S).
column_entries([Os|Oss], [Id|Ids], Which, [List|Lists], S0, S) :-
    arg(Id, Os, Entry),
    arg(Which, Entry, List),
    List \== [],
    arg(3, Entry, P),
    S1 is S0 + P,
    column_entries(Oss, Ids, Which, Lists, S1, S).

suffix_tables([], F, D, Empty, []) :-
    empty_table(F, D, Empty).
suffix_tables([List|Lists], F, D, Here, [After|Sufs]) :-
    suffix_tables(Lists, F, D, After, Sufs),
    combined_table(List, After, F, D, Here).

%   empty_table(+F, +D, -Table): the table of no columns: closeness 0-0
%   with no moves, for the target F-D.  (A cell that no choice makes is
%   left unbound: test it with nonvar/1 before reading it.)
empty_table(F, D, Table) :-
    Size is (F + 1) * (D + 1),
    functor(Table, cells, Size),
    nb_setarg(1, Table, m(0, 0, 0)).

%   combined_table(+Options, +After, +F, +D, -Table): the table of one
%   more column with Options before the columns of table After.
combined_table(Options, After, F, D, Table) :-
    functor(After, _, Size),
    functor(Table, cells, Size),
    Stride is D + 1,
    combine_options(Options, After, F, D, Stride, Table).

combine_options([], _, _, _, _, _).
combine_options([f(F1, D1, NT, NP, _, _, L, _, _, _, _)|Os], After, F, D,
                Stride, Table) :-
    FM is F - F1,
    DM is D - D1,
    (   FM >= 0,
        DM >= 0
    ->  Shift is F1 * Stride + D1,
        combine_rows(0, FM, DM, Stride, Shift, After, m(NT, NP, L), Table)
    ;   true
    ),
    combine_options(Os, After, F, D, Stride, Table).

%   Rows FA = 0..FM of After, cells DA = 0..DM of each: those whose sum
%   with the option stays within the target.
combine_rows(FA, FM, DM, Stride, Shift, After, M, Table) :-
    (   FA > FM
    ->  true
    ;   J0 is FA * Stride + 1,
        J1 is J0 + DM,
        combine_cells(J0, J1, Shift, After, M, Table),
        FA1 is FA + 1,
        combine_rows(FA1, FM, DM, Stride, Shift, After, M, Table)
    ).

combine_cells(J, J1, Shift, After, M, Table) :-
    (   J > J1
    ->  true
    ;   arg(J, After, Cell),
        (   nonvar(Cell)
        ->  Cell = m(TA, PA, LA),
            M = m(NT, NP, L),
            I is J + Shift,
            T2 is NT + TA, P2 is NP + PA, L2 is L + LA,
            arg(I, Table, Old),
            (   var(Old)
            ->  setarg(I, Table, m(T2, P2, L2))
            ;   Old = m(T0, P0, L0),
                (   T2 >= T0, P2 >= P0, L2 >= L0
                ->  true
                ;   T is min(T0, T2), P is min(P0, P2), L3 is min(L0, L2),
                    setarg(I, Table, m(T, P, L3))
                )
            )
        ;   true
        ),
        J2 is J + 1,
        combine_cells(J2, J1, Shift, After, M, Table)
    ).

%   column_figures(+ColumnOptions, +Ids, +F-D, -Lists, -Sufs, -S): as
%   column_options/6, with per column the least (and greatest) figures
%   of the columns after it, s(MinF, MaxF, MinD, MaxD, MinTakes, MinPuts,
%   MinLow), instead of a table.
column_figures(ColumnOptions, Ids, F-_, Lists, Sufs, S) :-
    (   F =:= 0
    ->  Which = 2, Own = 6
    ;   Which = 1, Own = 5
    ),
    figure_entries(ColumnOptions, Ids, Which, Own, Lists, Owns, 0, S),
    suffix_figures(Owns, _, Sufs).

figure_entries([], [], _, _, [], [], S, S).
figure_entries([Os|Oss], [Id|Ids], Which, OwnArg, [List|Lists], [Own|Owns],
               S0, S) :-
    arg(Id, Os, Entry),
    arg(Which, Entry, List),
    List \== [],
    arg(OwnArg, Entry, Own),
    arg(3, Entry, P),
    S1 is S0 + P,
    figure_entries(Oss, Ids, Which, OwnArg, Lists, Owns, S1, S).

suffix_figures([], s(0, 0, 0, 0, 0, 0, 0), []).
suffix_figures([Own|Owns], Here, [After|Sufs]) :-
    suffix_figures(Owns, After, Sufs),
    Own = s(F0, F1, D0, D1, T0, P0, L0),
    After = s(AF0, AF1, AD0, AD1, AT0, AP0, AL0),
    HF0 is AF0 + F0, HF1 is AF1 + F1,
    HD0 is AD0 + D0, HD1 is AD1 + D1,
    HT0 is AT0 + T0, HP0 is AP0 + P0, HL0 is AL0 + L0,
    Here = s(HF0, HF1, HD0, HD1, HT0, HP0, HL0).

figure_way([], [], 0, 0, _, S, NT, NP, SH, SL, f(NT, NP, S, SH, SL), []).
figure_way([List|Lists], [s(AF0, AF1, AD0, AD1, AT0, AP0, AL0)|Sufs], F0, D0,
           R, S, NT0, NP0, SH0, SL0, Sums, [C|Cs]) :-
    member(C, List),
    C = f(F1, D1, _, _, _, _, _, _, _, _, _),
    F is F0 - F1,
    F >= AF0, F =< AF1,
    D is D0 - D1,
    D >= AD0, D =< AD1,
    way_step(C, m(AT0, AP0, AL0), R, S, f(NT0, NP0, SH0, SL0),
             f(NT, NP, SH, SL)),
    figure_way(Lists, Sufs, F, D, R, S, NT, NP, SH, SL, Sums, Cs).

%   The ways, depth first over the columns: a partial way is dropped as
%   soon as the columns after it cannot make exactly the closeness left,
%   or its takes or puts with the least of those after it (for that
%   closeness) exceed R, or its lowest end positions with the least
%   after it exceed S.  A table `free` (the first column's, in
%   memo_ways/7: building it costs more than trying the first two
%   columns' options against the third's table) prunes by the way so
%   far alone.
outcome_way([], [], _, 0, 0, _, S, NT, NP, SH, SL, f(NT, NP, S, SH, SL), []).
outcome_way([List|Lists], [After|Sufs], Stride, F0, D0, R, S, NT0, NP0, SH0,
            SL0, Sums, [C|Cs]) :-
    member(C, List),
    C = f(F1, D1, _, _, _, _, _, _, _, _, _),
    F is F0 - F1,
    F >= 0,
    D is D0 - D1,
    D >= 0,
    (   After == free
    ->  AT0 = 0, AP0 = 0, AL0 = 0
    ;   I is F * Stride + D + 1,
        arg(I, After, Cell),
        nonvar(Cell),
        Cell = m(AT0, AP0, AL0)
    ),
    way_step(C, m(AT0, AP0, AL0), R, S, f(NT0, NP0, SH0, SL0),
             f(NT, NP, SH, SL)),
    outcome_way(Lists, Sufs, Stride, F, D, R, S, NT, NP, SH, SL, Sums, Cs).

%   way_step(+Option, +Least, +R, +S, +Sums0, -Sums): the way's sums of
%   takes, puts, high and low ends with one more column's Option; fails
%   when its takes or puts with the Least m(Takes, Puts, Low) of the
%   columns after it exceed R, or its low ends with theirs exceed S.
way_step(f(_, _, NT1, NP1, _, H1, L1, _, _, _, _), m(AT0, AP0, AL0), R, S,
         f(NT0, NP0, SH0, SL0), f(NT, NP, SH, SL)) :-
    NT is NT0 + NT1,
    NT + AT0 =< R,
    NP is NP0 + NP1,
    NP + AP0 =< R,
    SL is SL0 + L1,
    SL + AL0 =< S,
    SH is SH0 + H1.

%   put_last_lower(+Top, +Sums, +Options, -H): sums_lower/4, where the
%   last move of a plan puts a block on some column: when no option
%   reaches its group with a last put at no cost more, and no block is
%   destroyed, the least over the columns of the bound with that
%   column's figures of a last put.  (Only for a situation off the
%   target: its plan has a last move.)
put_last_lower(Top, Sums, Cs, H) :-
    Sums = f(_, _, S, SH, _),
    (   S - SH > 0
    ;   member(C, Cs),
        arg(3, C, T),
        arg(10, C, T),
        arg(4, C, P),
        arg(11, C, P)
    ),
    !,
    sums_lower(Top, Sums, Cs, H).
put_last_lower(_, f(NT, NP, S, _, SL), Cs, H) :-
    S >= SL,
    last_put_columns(Cs, NT, NP, inf, H).

last_put_columns([], _, _, H, H).
last_put_columns([C|Cs], NT, NP, H0, H) :-
    arg(10, C, NTp),
    (   NTp == inf
    ->  H1 = H0
    ;   arg(3, C, NT1),
        arg(4, C, NP1),
        arg(11, C, NPp),
        H2 is max(NT - NT1 + NTp, NP - NP1 + NPp),
        (   H0 == inf
        ->  H1 = H2
        ;   H1 is min(H0, H2)
        )
    ),
    last_put_columns(Cs, NT, NP, H1, H).

sums_lower(Top, f(NT, NP, S, SH, SL), Cs, H) :-
    S >= SL,
    E is S - SH,
    (   E =< 0
    ->  H is max(NT, NP)
    ;   absorbers_lower(Cs, Top, NT, NP, S, SH, E, inf, H)
    ).

%   The least over the candidate absorbers X of Options of the bound
%   with X the column at the top at the last absorbed put.
absorbers_lower([], _, _, _, _, _, _, H, H).
absorbers_lower([f(_, _, NTX, NPX, PX, HX, _, Up, Down, _, _)|Cs], Top, NT, NP,
                S, SH, E, H0, H) :-
    (   ( Up == inf ; Down == inf )
    ->  H1 = H0
    ;   Others is max(NT - NTX, S - PX - (SH - HX) + Top - HX),
        Takes is Others + max(NTX, Down),
        Puts is NP - NPX + Up + E,
        H2 is max(Takes, Puts),
        (   H0 == inf
        ->  H1 = H2
        ;   H1 is min(H0, H2)
        )
    ),
    absorbers_lower(Cs, Top, NT, NP, S, SH, E, H1, H).
