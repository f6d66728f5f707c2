:- module(qgolog_blocks_optimal_shapes,
          [ column_profiles/7,          % +Scale, +Observed, +Goal, -Codes, -Table, -Used, -Counts
            aggregate_profiles/2,       % +Counts, -Sums
            monotone_plan/4,            % +Codes, +Table, +Counts, -Plan
            absorbing_plan/4            % +Codes, +Table, +Counts, -Plan
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The optimal planner's first shapes: monotone plans, one absorbing column

The column profiles of qgolog_blocks_optimal (per type: the interval of
net changes after which the goal holds, the takes possible, the puts to
the top, ...) and the two plan shapes it tries first, points 1 and 3 of
its module comment (where their proofs are): every column a pure giver,
taker or untouched (monotone_plan/4), and one column absorbing at the
top with lenders (absorbing_plan/4).  Both walk the columns' type codes
once and look each column's profile up in a table, so that no term per
column is made beyond the runs of the plan.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/optimal_types),
              [column_codes/4, code_counts/3, runs_moves/4, move_run/4]).

%!  column_profiles(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                  -Codes:list(integer), -Table, -Used:list(integer),
%!                  -Counts:list(pair)) is det.
%
%   Codes: the type code of every column (column_codes/4 of
%   qgolog_blocks_optimal_types); Table: a term whose argument Code is
%   Belief0-Profile for every code in Used (the codes in use, in order);
%   Counts: each distinct Profile-Count.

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

%!  aggregate_profiles(+Counts:list(pair), -Sums) is det.
%
%   Sums = sums(SumLo, SumHi, AnySink, AllTyped) over all columns.
%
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

%!  monotone_plan(+Codes:list(integer), +Table, +Counts:list(pair),
%!                -Plan:list) is semidet.
%
%   The monotone plan of point 1 of qgolog_blocks_optimal; fails when
%   the changes cannot be spread (the caller checks they can).
%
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

%!  absorbing_plan(+Codes:list(integer), +Table, +Counts:list(pair),
%!                 -Plan:list) is semidet.
%
%   The plan of one absorbing column of point 3 of qgolog_blocks_optimal,
%   the cheapest candidate that can be built; fails when none can.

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

