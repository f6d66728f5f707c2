:- module(qgolog_blocks_optimal_replay,
          [ plan_replay_closeness/4,    % +Tables, +N, +Plan, -Closeness
            runs_replay_closeness/5     % +Tables, +N, +TakeRuns, +PutRuns, -Closeness
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Replaying a long plan against the model, fast

The type-level planners (qgolog_blocks_optimal_destroy) return plans of
millions of moves; before one is returned it is replayed against the
paper model.  The columns' beliefs are coded as integers (one block of
codes per group of columns sharing a belief table, computed with the
model by qgolog_blocks_belief_table) and kept in one term, and a run of
equal moves move(X, Y) is applied at once: X's code after K takes in a
row (the precondition is checked by the table of takes in a row), Y's
after K puts (a put at the top keeps the belief).

runs_replay_closeness/5 replays a plan given as the two run lists that
qgolog_blocks_optimal_types:runs_moves/4 zips into its moves (the K-th
take with the K-th put): the same moves, a run at a time, so that a
plan of millions of moves is checked in time proportional to its runs.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).

%!  plan_replay_closeness(+Tables:list, +N:nonneg, +Plan:list,
%!                        -Closeness) is semidet.
%
%   Plan (a list of move(X, Y), X and Y in 1..N) replayed on the N
%   columns: Tables has one tt(Trans, Close, Goal, Belief0, Indices) per
%   group of columns (Indices) that share the belief table Trans and
%   Close of qgolog_blocks_belief_table, a goal and a start belief.
%   Fails when a move names one column twice or takes from a column
%   whose main belief is zero; else Closeness = Failing-Distance of the
%   end.

plan_replay_closeness(Tables, N, Plan, F-D) :-
    replay_tables(Tables, N, State, TakeRunT, PutRunT, CloseT),
    replay_moves(Plan, State, TakeRunT, PutRunT),
    state_closeness(State, CloseT, F-D).

%!  runs_replay_closeness(+Tables:list, +N:nonneg, +TakeRuns:list,
%!                        +PutRuns:list, -Closeness) is semidet.
%
%   As plan_replay_closeness/4 for the plan that pairs the K-th take of
%   TakeRuns with the K-th put of PutRuns (lists of Column-Count, as
%   qgolog_blocks_optimal_types:runs_moves/4 takes them); fails also
%   when the two lists do not have the same number of letters.

runs_replay_closeness(Tables, N, TakeRuns, PutRuns, F-D) :-
    replay_tables(Tables, N, State, TakeRunT, PutRunT, CloseT),
    replay_runs(TakeRuns, PutRuns, State, TakeRunT, PutRunT),
    state_closeness(State, CloseT, F-D).

replay_tables(Tables, N, State, TakeRunT, PutRunT, CloseT) :-
    foldl(type_codes, Tables, Rows, 1, _),
    append(Rows, AllRows),
    findall(TC, member(r(TC, _, _, _), AllRows), TCs),
    findall(PC, member(r(_, PC, _, _), AllRows), PCs),
    findall(CF-CD, member(r(_, _, CF, CD), AllRows), Cs),
    TakeT =.. [t|TCs],
    PutT =.. [p|PCs],
    CloseT =.. [c|Cs],
    length(TCs, NC),
    numlist(1, NC, AllCodes),
    maplist(take_run_codes(TakeT), AllCodes, TakeRuns),
    maplist(put_run_codes(PutT), AllCodes, PutRuns),
    TakeRunT =.. [t|TakeRuns],
    PutRunT =.. [p|PutRuns],
    functor(State, s, N),
    foldl(start_codes(State), Tables, 1, _).

state_closeness(State, CloseT, F-D) :-
    functor(State, _, N),
    state_closeness(1, N, State, CloseT, 0-0, F-D).

state_closeness(I, N, State, CloseT, F0-D0, FD) :-
    (   I > N
    ->  FD = F0-D0
    ;   arg(I, State, Code),
        arg(Code, CloseT, F1-D1),
        F is F0 + F1,
        D is D0 + D1,
        I1 is I + 1,
        state_closeness(I1, N, State, CloseT, F-D, FD)
    ).

%   The rows of one type: for each of its beliefs (standard order), the
%   code after a take (0: not possible) and a put, and the closeness.
type_codes(tt(Trans, Close, G, _, _), Rows, Off, Off1) :-
    assoc_to_keys(Trans, Bs),
    length(Bs, NB),
    Off1 is Off + NB,
    End is Off1 - 1,
    numlist(Off, End, Codes),
    pairs_keys_values(BCs, Bs, Codes),
    list_to_assoc(BCs, CodeOf),
    maplist(belief_row(Trans, Close, G, CodeOf), Bs, Rows).

belief_row(Trans, Close, G, CodeOf, B, r(TC, PC, F, D)) :-
    get_assoc(B, Trans, t(BT, BP)),
    (   BT == none
    ->  TC = 0
    ;   get_assoc(BT, CodeOf, TC)
    ),
    get_assoc(BP, CodeOf, PC),
    get_assoc(G-B, Close, c(F, D)).

start_codes(State, tt(Trans, _, _, B0, Is), Off, Off1) :-
    assoc_to_keys(Trans, Bs),
    length(Bs, NB),
    Off1 is Off + NB,
    nth0(K, Bs, B1),
    B1 == B0,
    !,
    Code is Off + K,
    forall(member(I, Is), nb_setarg(I, State, Code)).

%   take_run_codes(+TakeT, +Code, -Run): Run = r(Code, C1, ..., Cn), the
%   codes after 0, 1, ..., n takes in a row from Code, n the takes the
%   precondition allows in a row.  put_run_codes/3: the codes after 0,
%   1, ..., m puts, m the puts until the top absorbs (a put there keeps
%   the code).
take_run_codes(TakeT, Code, Run) :-
    code_chain(TakeT, Code, Cs),
    Run =.. [r, Code|Cs].

code_chain(TakeT, Code, Cs) :-
    arg(Code, TakeT, C1),
    (   C1 =:= 0
    ->  Cs = []
    ;   Cs = [C1|Cs1],
        code_chain(TakeT, C1, Cs1)
    ).

put_run_codes(PutT, Code, Run) :-
    put_codes(PutT, Code, Cs),
    Run =.. [r, Code|Cs].

put_codes(PutT, Code, Cs) :-
    arg(Code, PutT, C1),
    (   C1 =:= Code
    ->  Cs = []
    ;   Cs = [C1|Cs1],
        put_codes(PutT, C1, Cs1)
    ).

%   A run of K equal moves move(X, Y) is applied at once: X's code after
%   K takes in a row (none if the precondition stops it first: the plan
%   is not valid), Y's after K puts.
replay_moves([], _, _, _).
replay_moves([Move|Ms], State, TakeRunT, PutRunT) :-
    Move = move(X, Y),
    run_length(Ms, Move, 1, K, Rest),
    replay_run(X, Y, K, State, TakeRunT, PutRunT),
    replay_moves(Rest, State, TakeRunT, PutRunT).

%   The runs zipped as runs_moves/4 zips them, a run of equal moves at
%   a time.
replay_runs([], [], _, _, _).
replay_runs([X-NX|Xs], [Y-NY|Ys], State, TakeRunT, PutRunT) :-
    K is min(NX, NY),
    replay_run(X, Y, K, State, TakeRunT, PutRunT),
    NX1 is NX - K,
    NY1 is NY - K,
    rest_run(NX1, X, Xs, Xs1),
    rest_run(NY1, Y, Ys, Ys1),
    replay_runs(Xs1, Ys1, State, TakeRunT, PutRunT).

rest_run(0, _, Rs, Rs) :- !.
rest_run(N, I, Rs, [I-N|Rs]).

%   K moves move(X, Y) in a row: X's code after K takes (the run table
%   has no such argument when the precondition stops it first: the
%   plan is not valid), Y's after K puts.
replay_run(X, Y, K, State, TakeRunT, PutRunT) :-
    X \== Y,
    K1 is K + 1,
    arg(X, State, CX0),
    arg(CX0, TakeRunT, TakeRun),
    arg(K1, TakeRun, CX),
    arg(Y, State, CY0),
    arg(CY0, PutRunT, PutRun),
    functor(PutRun, _, M1),
    KY is min(K1, M1),
    arg(KY, PutRun, CY),
    nb_setarg(X, State, CX),
    nb_setarg(Y, State, CY).

run_length([M|Ms], Move, K0, K, Rest) :-
    M == Move,
    !,
    K1 is K0 + 1,
    run_length(Ms, Move, K1, K, Rest).
run_length(Rest, _, K, K, Rest).
