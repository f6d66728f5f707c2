:- module(qgolog_blocks_optimal_knapsack,
          [ knapsack/6                  % +Mode, +Groups, +Budget, +Target, -Cost, -Counts
          ]).

/** <module> A multiple-choice knapsack over column types, exactly

Each column takes one option (an end of its column, qgolog_blocks_optimal_types)
with an integer weight and cost; columns come in types of N equal
columns.  knapsack/6 finds the least sum of costs under a budget on the
sum of weights, in time that depends on the options and their weights,
not on the counts: the LP optimum first, then a search over deviations
from it that provably contains an optimum (the proof is at knapsack/6).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).

%!  knapsack(+Mode, +Groups:list, +Budget:nonneg, +Target, -Cost:integer,
%!           -Counts:list) is semidet.
%
%   Groups: per type g(Id, N, Options), Options o(E, Weight, Cost) with
%   Weight >= 0 and some option of weight 0.  Cost is the least sum of
%   costs, one option per column, with sum of weights =< Budget (Mode =
%   le) or = Budget (Mode = eq, searched only for a cost =< Target, and
%   failing when none is found); Counts a list of Id-E-Count.
%
%   LP first: per type the lower convex hull of its options (weight,
%   cost), all hull steps of all types in order of saving per unit of
%   weight, applied while the budget lasts; the step that does not fit
%   is applied to as many columns as fit (R, the LP optimum rounded
%   down; Lambda the saving per unit of that step, 0 if all fit, and
%   Slack = Budget - weight of R < that step's weight).  Every option e
%   of a column placed in o by R has a reduced cost Gamma = C(e) - C(o)
%   + Lambda (W(e) - W(o)) >= 0.  Then a search over deviations from R.
%
%   Proof that the search finds the optimum (Mode = le).  Let Z be an
%   optimal choice, D the columns where Z and R differ, delta_i = W(Z_i)
%   - W(R_i), |delta_i| =< M.  C(Z) - C(R) = sum Gamma_i - Lambda sum
%   delta_i and sum delta_i =< Slack.  (a) If a nonempty subset of D has
%   sum delta = 0, putting those columns back as in R keeps the weight
%   and changes the cost by - sum Gamma =< 0: another optimum with fewer
%   deviations.  (b) Order D so that the partial sums of delta stay in
%   (-M, M] while both signs are left (add a positive one when the sum
%   is =< 0, else a negative one); with no zero-sum subset, no partial
%   sum repeats, so this part has at most 2M columns.  (c) The rest has
%   one sign: positive ones make sum delta > -M + their number, so fewer
%   than Slack + M =< 2M; negative ones need Lambda > 0 (if Lambda = 0,
%   R is the unconstrained optimum and fits), and then C(Z) =< C(R) gives
%   Lambda sum delta >= sum Gamma >= 0, so fewer than M.  So some optimum
%   has at most 4M deviations, every partial sum of their deltas lies in
%   [-4M^2, 4M^2], and sum Gamma =< Lambda Slack, so a target option of
%   Gamma > 0 is used at most Lambda Slack / Gamma times.  The search
%   enumerates all choices within these limits (per type and placement
%   in R at most min(count, 4M) deviations, sums of deltas in that
%   window, Gamma sums at most Lambda Slack), keeping per sum of deltas
%   the least cost (for one sum of deltas, a lower cost is a lower Gamma
%   sum), so it finds an optimum.  Here M is the largest |delta| of the
%   targets with Gamma =< Lambda Slack, at most twice the top position:
%   the search's size does not depend on the counts.  (Mode = eq only
%   needs a choice that meets Target, found the same way; it proves
%   nothing, the bound does.)
knapsack(Mode, Groups, Budget, Target, Cost, Counts) :-
    maplist(group_hull, Groups, Hulls),
    lp_rounded(Hulls, Budget, R, Lambda, Slack),
    foldl(placement_cost(Groups), R, 0, CR),
    (   Mode == le, Lambda =:= 0
    ->  Cost = CR, Counts = R
    ;   (   Mode == le
        ->  GMax is Lambda * Slack
        ;   GMax is Target - CR + Lambda * Slack
        ),
        GMax >= 0,
        deviation_items(Groups, R, Lambda, GMax, Items, M),
        DMax is 4 * max(M, 1),
        Window is max(DMax * max(M, 1), Slack + DMax),
        list_to_assoc([0-v(0, 0, [])], S0),
        foldl(group_deviations(Lambda, GMax, Window, DMax), Items, S0, States),
        assoc_to_list(States, Final),
        (   Mode == le
        ->  findall(V-Devs, ( member(K-v(V, _, Devs), Final), K =< Slack ),
                    Cands)
        ;   findall(V-Devs, ( member(K-v(V, _, Devs), Final), K =:= Slack,
                              CR + V =< Target ),
                    Cands)
        ),
        keysort(Cands, [Best-Devs|_]),
        Cost is CR + Best,
        apply_deviations(Devs, R, Counts)
    ).

placement_cost(Groups, Id-E-N, C0, C) :-
    memberchk(g(Id, _, Opts), Groups),
    memberchk(o(E, _, CE), Opts),
    C is C0 + N * CE.

%   The lower convex hull of a type's options, lightest first: h(Id, N,
%   Start, Steps), Steps s(FromE, ToE, DW, DC) with savings per unit of
%   weight strictly decreasing.
group_hull(g(Id, N, Opts), h(Id, N, E0, Steps)) :-
    findall(W-C-E, member(o(E, W, C), Opts), Pts0),
    msort(Pts0, Pts1),
    staircase(Pts1, none, Stair),
    lower_hull(Stair, [], HullRev),
    reverse(HullRev, Hull),
    Hull = [_-_-E0|_],
    hull_steps(Hull, Steps).

%   Points with a cost below every lighter (or equal weight) point's.
staircase([], _, []).
staircase([W-C-E|Ps], Best, Stair) :-
    (   ( Best == none ; C < Best )
    ->  Stair = [W-C-E|Stair1],
        staircase(Ps, C, Stair1)
    ;   staircase(Ps, Best, Stair)
    ).

lower_hull([], H, H).
lower_hull([P|Ps], H0, H) :-
    pop_concave(H0, P, H1),
    lower_hull(Ps, [P|H1], H).

%   Drop the last hull point while it does not lie strictly below the
%   segment from the one before it to P.
pop_concave([B, A|H], P, H1) :-
    A = WA-CA-_, B = WB-CB-_, P = WP-CP-_,
    (CB - CA) * (WP - WA) >= (CP - CA) * (WB - WA),
    !,
    pop_concave([A|H], P, H1).
pop_concave(H, _, H).

hull_steps([P|Ps], Steps) :-
    hull_steps_(Ps, P, Steps).

hull_steps_([], _, []).
hull_steps_([WB-CB-EB|Ps], WA-CA-EA, [s(EA, EB, DW, DC)|Ss]) :-
    DW is WB - WA,
    DC is CB - CA,
    hull_steps_(Ps, WB-CB-EB, Ss).

%   lp_rounded(+Hulls, +Budget, -R, -Lambda, -Slack)
lp_rounded(Hulls, Budget, R, Lambda, Slack) :-
    findall(Ratio-step(Id, N, From, To, DW),
            ( member(h(Id, N, _, Steps), Hulls),
              member(s(From, To, DW, DC), Steps),
              Ratio is -DC rdiv DW ),
            Keyed0),
    sort(1, @>=, Keyed0, Keyed),
    findall(Id-E0, member(h(Id, _, E0, _), Hulls), Starts),
    pairs_keys_values(Keyed, _, StepsInOrder),
    apply_steps(StepsInOrder, Keyed, Budget, Starts, Hulls, R, Lambda, Slack).

apply_steps([], _, Rem, Placement, Hulls, R, 0, Rem) :-
    placement_counts(Placement, Hulls, [], R).
apply_steps([step(Id, N, _, To, DW)|Ss], [Ratio-_|Ks], Rem0, Pl0, Hulls,
            R, Lambda, Slack) :-
    Need is N * DW,
    (   Need =< Rem0
    ->  Rem is Rem0 - Need,
        selectchk(Id-_, Pl0, Pl1),
        apply_steps(Ss, Ks, Rem, [Id-To|Pl1], Hulls, R, Lambda, Slack)
    ;   K is Rem0 // DW,
        Slack is Rem0 - K * DW,
        Lambda = Ratio,
        placement_counts(Pl0, Hulls, [Id-To-K], R)
    ).

%   Counts of R: every type at its placed option, except K columns of
%   the partly applied step's type at its upper end.
placement_counts(Placement, Hulls, Partial, R) :-
    findall(Cnt, ( member(Id-E, Placement),
                   memberchk(h(Id, N, _, _), Hulls),
                   (   memberchk(Id-To-K, Partial)
                   ->  N1 is N - K,
                       ( Cnt = Id-E-N1 ; Cnt = Id-To-K )
                   ;   Cnt = Id-E-N
                   )
                 ),
            R0),
    exclude([_-_-0]>>true, R0, R).

%   Items: per placement Id-O-Cnt of R, i(Id, O, Cap, Targets) with
%   Targets t(E, Delta, DC, Gamma), Gamma =< GMax; M the largest |Delta|.
deviation_items(Groups, R, Lambda, GMax, Items, M) :-
    findall(i(Id, O, Cnt, Ts),
            ( member(Id-O-Cnt, R),
              memberchk(g(Id, _, Opts), Groups),
              memberchk(o(O, WO, CO), Opts),
              findall(t(E, Delta, DC, Gamma),
                      ( member(o(E, WE, CE), Opts),
                        E \== O,
                        Delta is WE - WO,
                        DC is CE - CO,
                        Gamma is DC + Lambda * Delta,
                        Gamma =< GMax ),
                      Ts),
              Ts \== []
            ),
            Items),
    aggregate_all(max(A), ( member(i(_, _, _, Ts), Items),
                            member(t(_, Delta, _, _), Ts),
                            A is abs(Delta) ),
                  M0),
    (   M0 == -inf
    ->  M = 0
    ;   M = M0
    ).

%   States: assoc Sum-of-Deltas -> v(CostChange, GammaSum, Devs).  A
%   target with Gamma > 0 is used at most GMax / Gamma times.  When the
%   placement has columns enough for every target's most copies, the
%   targets are independent bounded items (added in binary pieces);
%   otherwise deviations are added one at a time, at most Cnt of them.
group_deviations(Lambda, GMax, Window, DMax, i(Id, O, Cnt, Ts), S0, S) :-
    maplist(target_cap(GMax, DMax), Ts, Caps),
    sum_list(Caps, CapSum),
    (   CapSum =< Cnt
    ->  foldl(target_pieces(Id, O, GMax, Window), Ts, Caps, S0, S)
    ;   Cap is min(Cnt, DMax),
        add_deviations(Cap, Id, O, Ts, Lambda, GMax, Window, S0, S)
    ).

target_cap(GMax, DMax, t(_, _, _, Gamma), Cap) :-
    (   Gamma =:= 0
    ->  Cap = DMax
    ;   Cap is min(DMax, floor(GMax / Gamma))
    ).

%   Copies 1, 2, 4, ... of one target, the last piece making up Cap.
target_pieces(Id, O, GMax, Window, T, Cap, S0, S) :-
    pieces(Cap, 1, Pieces),
    foldl(add_piece(Id, O, GMax, Window, T), Pieces, S0, S).

pieces(Cap, P, Pieces) :-
    (   Cap =< 0
    ->  Pieces = []
    ;   P >= Cap
    ->  Pieces = [Cap]
    ;   Pieces = [P|Ps],
        Cap1 is Cap - P,
        P1 is 2 * P,
        pieces(Cap1, P1, Ps)
    ).

add_piece(Id, O, GMax, Window, t(E, Delta, DC, Gamma), K, S0, S) :-
    Delta1 is K * Delta, DC1 is K * DC, Gamma1 is K * Gamma,
    length(Devs, K),
    maplist(=(Id-O-E), Devs),
    assoc_to_list(S0, States),
    foldl(extend_piece(Delta1, DC1, Gamma1, Devs, GMax, Window), States,
          S0, S).

extend_piece(Delta, DC, Gamma, New, GMax, Window, K-v(V, G, Devs), S0, S) :-
    K1 is K + Delta,
    G1 is G + Gamma,
    V1 is V + DC,
    (   abs(K1) =< Window,
        G1 =< GMax,
        (   get_assoc(K1, S0, v(VOld, _, _))
        ->  V1 < VOld
        ;   true
        )
    ->  append(New, Devs, Devs1),
        put_assoc(K1, S0, v(V1, G1, Devs1), S)
    ;   S = S0
    ).

add_deviations(Cap, Id, O, Ts, Lambda, GMax, Window, S0, S) :-
    (   Cap =:= 0
    ->  S = S0
    ;   assoc_to_list(S0, States),
        foldl(extend_state(Id, O, Ts, GMax, Window), States, S0-false,
              S1-Changed),
        (   Changed == true
        ->  Cap1 is Cap - 1,
            add_deviations(Cap1, Id, O, Ts, Lambda, GMax, Window, S1, S)
        ;   S = S1
        )
    ).

extend_state(Id, O, Ts, GMax, Window, K-v(V, G, Devs), Acc0, Acc) :-
    foldl(extend_one(Id, O, K, V, G, Devs, GMax, Window), Ts, Acc0, Acc).

extend_one(Id, O, K, V, G, Devs, GMax, Window, t(E, Delta, DC, Gamma),
           S0-C0, S-C) :-
    K1 is K + Delta,
    G1 is G + Gamma,
    V1 is V + DC,
    (   abs(K1) =< Window,
        G1 =< GMax,
        (   get_assoc(K1, S0, v(VOld, _, _))
        ->  V1 < VOld
        ;   true
        )
    ->  put_assoc(K1, S0, v(V1, G1, [Id-O-E|Devs]), S),
        C = true
    ;   S = S0, C = C0
    ).

apply_deviations([], R, R).
apply_deviations([Id-O-E|Ds], R0, R) :-
    add_count(Id-O, -1, R0, R1),
    add_count(Id-E, 1, R1, R2),
    apply_deviations(Ds, R2, R).

add_count(Id-E, Add, R0, R) :-
    (   selectchk(Id-E-N0, R0, R1)
    ->  N is N0 + Add,
        (   N =:= 0
        ->  R = R1
        ;   R = [Id-E-N|R1]
        )
    ;   R = [Id-E-Add|R0]
    ).

