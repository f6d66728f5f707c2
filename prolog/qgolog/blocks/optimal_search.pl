:- module(qgolog_blocks_optimal_search,
          [ reduced_search/5            % +Scale, +Observed, +Goal, -Plan, -Reached
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Exact breadth-first search of the joint beliefs, reduced by symmetry

The last resort of qgolog_blocks_optimal for small scenarios: a
breadth-first search over the columns' joint beliefs, on small integer
codes (qgolog_blocks_belief_table).  Columns with the same goal and
belief are interchangeable, so only one of each class is tried as the
giver X or the taker Y of a move, and visited states are compared as
multisets (a number whose digits are the sorted codes).  The search
stops at the first goal situation, or at a situation whose closeness
meets the lower bound of qgolog_blocks_plan_bound (no reachable
situation is closer), else it explores all and returns the closest.
Exponential in the columns: qgolog_blocks_optimal calls it for at most
8 columns.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/plan_bound)).

%!  reduced_search(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                 -Plan:list, -Reached:boolean) is det.
%
%   Plan is a shortest plan to a closest situation (Reached = true when
%   every goal holds), by the search of the module comment.

reduced_search(Scale, Observed, Goal, Plan, Reached) :-
    maplist(observed_belief(Scale), Observed, Bs0),
    belief_table(Scale, Goal, Bs0, Table),
    coded_table(Table, Goal, Bs0, Coded, Codes0),
    codes_closeness(Coded, Codes0, 0, C0),
    Coded = coded(_, _, _, Base),
    codes_key(Base, Codes0, Key0),
    list_to_assoc([Key0-true], Vis0),
    plan_lower_bound(Scale, Observed, Goal, k(BF, BD, _)),
    Bound = BF-BD,
    (   C0 = k(0, _, _)
    ->  Plan = [], Reached = true
    ;   C0 = k(F0, D0, _), F0-D0 @=< Bound
    ->  Plan = [], Reached = false
    ;   search_levels([Codes0-[]], [], Coded-Bound, 0, Vis0,
                      best(C0, []), Plan, Reached)
    ).

%   coded_table(+Table, +Goal, +Beliefs0, -Coded, -Codes0): the search
%   works on small integers.  A column's code is (GoalIndex - 1) * NB +
%   BeliefId (goals and the NB beliefs numbered from 1 in standard
%   order), so two columns are interchangeable iff their codes are
%   equal; a state is the list of its columns' codes, and its key the
%   number whose digits in base NG * NB + 1 are its sorted codes.
%   Coded is coded(Take, Put, Close, Base): terms with one argument per
%   code, the code after a take (0 when the precondition forbids it),
%   after a put, and c(Failing, Distance).
coded_table(table(Trans, Close), Goal, Bs0, coded(Take, Put, CloseT, Base),
            Codes0) :-
    assoc_to_keys(Trans, Beliefs),
    length(Beliefs, NB),
    numlist(1, NB, Ids),
    pairs_keys_values(BIs, Beliefs, Ids),
    list_to_assoc(BIs, IdOf),
    sort(Goal, GoalSet),
    length(GoalSet, NG),
    numlist(1, NG, GIs),
    pairs_keys_values(GGIs, GoalSet, GIs),
    list_to_assoc(GGIs, GIOf),
    findall(T-P-C,
            ( member(G-GI, GGIs),
              member(B, Beliefs),
              belief_codes(Trans, Close, IdOf, NB, G, GI, B, T, P, C)
            ),
            Rows),
    maplist(arg(1), Rows, TPs),
    maplist(arg(2), Rows, Cs),
    maplist(arg(1), TPs, Ts),
    maplist(arg(2), TPs, Ps),
    Take =.. [t|Ts],
    Put =.. [p|Ps],
    CloseT =.. [c|Cs],
    Base is NG * NB + 1,
    maplist(column_code(IdOf, GIOf, NB), Goal, Bs0, Codes0).

belief_codes(Trans, Close, IdOf, NB, G, GI, B, TC, PC, c(F, D)) :-
    get_assoc(B, Trans, t(BT, BP)),
    (   BT == none
    ->  TC = 0
    ;   get_assoc(BT, IdOf, TId),
        TC is (GI - 1) * NB + TId
    ),
    get_assoc(BP, IdOf, PId),
    PC is (GI - 1) * NB + PId,
    get_assoc(G-B, Close, c(F, D)).

column_code(IdOf, GIOf, NB, G, B, Code) :-
    get_assoc(G, GIOf, GI),
    get_assoc(B, IdOf, Id),
    Code is (GI - 1) * NB + Id.

codes_key(Base, Codes, Key) :-
    msort(Codes, Sorted),
    foldl(key_digit(Base), Sorted, 0, Key).

key_digit(Base, C, K0, K) :-
    K is K0 * Base + C.

%   k(Failing, Distance, Moves) of a state (table_closeness/5).
codes_closeness(coded(_, _, Close, _), Codes, Moves, k(F, D, Moves)) :-
    foldl(code_closeness(Close), Codes, 0-0, F-D).

code_closeness(Close, Code, F0-D0, F-D) :-
    arg(Code, Close, c(F1, D1)),
    F is F0 + F1,
    D is D0 + D1.

search_levels([], [], _, _, _, best(_, Rev), Plan, false) :-
    !,
    reverse(Rev, Plan).
search_levels([], Next, Table, D0, Vis, Best, Plan, Reached) :-
    !,
    D is D0 + 1,
    search_levels(Next, [], Table, D, Vis, Best, Plan, Reached).
search_levels([Codes-Rev|Front], Next0, Table, D, Vis0, Best0,
              Plan, Reached) :-
    D1 is D + 1,
    Table = Coded-_,
    representative_moves(Coded, Codes, Moves),
    search_expand(Moves, Codes, Rev, Table, D1, Vis0, Vis,
                  Next0, Next, Best0, Best, Found),
    (   Found = found(FRev)
    ->  reverse(FRev, Plan), Reached = true
    ;   Found = closest(FRev)
    ->  reverse(FRev, Plan), Reached = false
    ;   search_levels(Front, Next, Table, D, Vis, Best, Plan, Reached)
    ).

%   One move per pair of classes (equal codes: same goal, same belief)
%   of columns: X is the first column of its class that can give, Y the
%   first column of its class among the other columns.
representative_moves(coded(Take, _, _, _), Codes, Moves) :-
    numbered(Codes, 1, ICs),
    firsts(ICs, [], Xs),
    foldl(giver_moves(Take, ICs), Xs, Moves, []).

numbered([], _, []).
numbered([C|Cs], I, [I-C|ICs]) :-
    I1 is I + 1,
    numbered(Cs, I1, ICs).

%   The first column of each class, in column order.
firsts([], _, []).
firsts([I-C|ICs], Seen, Firsts) :-
    (   memberchk(C, Seen)
    ->  firsts(ICs, Seen, Firsts)
    ;   Firsts = [I-C|Firsts1],
        firsts(ICs, [C|Seen], Firsts1)
    ).

giver_moves(Take, ICs, X-CX, Moves0, Moves) :-
    arg(CX, Take, TX),
    (   TX =:= 0
    ->  Moves0 = Moves
    ;   takers(ICs, X, [], Moves0, Moves)
    ).

takers([], _, _, Moves, Moves).
takers([I-C|ICs], X, Seen, Moves0, Moves) :-
    (   I =:= X
    ->  takers(ICs, X, Seen, Moves0, Moves)
    ;   memberchk(C, Seen)
    ->  takers(ICs, X, Seen, Moves0, Moves)
    ;   Moves0 = [move(X, I)|Moves1],
        takers(ICs, X, [C|Seen], Moves1, Moves)
    ).

search_expand([], _, _, _, _, Vis, Vis, Next, Next, Best, Best, none).
search_expand([move(X,Y)|Ms], Codes, Rev, Table, D, Vis0, Vis,
              Next0, Next, Best0, Best, Found) :-
    Table = Coded-Bound,
    coded_move(Coded, X, Y, Codes, Codes1),
    Coded = coded(_, _, _, Base),
    codes_key(Base, Codes1, Key),
    (   get_assoc(Key, Vis0, _)
    ->  search_expand(Ms, Codes, Rev, Table, D, Vis0, Vis,
                      Next0, Next, Best0, Best, Found)
    ;   put_assoc(Key, Vis0, true, Vis1),
        Rev1 = [move(X,Y)|Rev],
        codes_closeness(Coded, Codes1, D, C),
        (   C = k(0, _, _)
        ->  Found = found(Rev1), Vis = Vis1, Next = Next0, Best = Best0
        ;   C = k(F, Dist, _),
            F-Dist @=< Bound
        ->  Found = closest(Rev1), Vis = Vis1, Next = Next0, Best = Best0
        ;   Best0 = best(C0, _),
            (   C @< C0
            ->  Best1 = best(C, Rev1)
            ;   Best1 = Best0
            ),
            search_expand(Ms, Codes, Rev, Table, D, Vis1, Vis,
                          [Codes1-Rev1|Next0], Next, Best1, Best, Found)
        )
    ).

%   The codes after move(X, Y) (X can give: representative_moves/3).
coded_move(coded(Take, Put, _, _), X, Y, Codes0, Codes) :-
    coded_move_(Codes0, 1, X, Y, Take, Put, Codes).

coded_move_([], _, _, _, _, _, []).
coded_move_([C|Cs], I, X, Y, Take, Put, [C1|Cs1]) :-
    (   I =:= X
    ->  arg(C, Take, C1)
    ;   I =:= Y
    ->  arg(C, Put, C1)
    ;   C1 = C
    ),
    I1 is I + 1,
    coded_move_(Cs, I1, X, Y, Take, Put, Cs1).
