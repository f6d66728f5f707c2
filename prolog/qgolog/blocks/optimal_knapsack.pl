:- module(qgolog_blocks_optimal_knapsack,
          [ knapsack/6,                 % +Mode, +Groups, +Budget, +Target, -Cost, -Counts
            knapsack_window/5,          % +Groups, +Lo, +Hi, +Target, -Result
            knapsack_window_lp/4        % +Groups, +Lo, +Hi, -Bound
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> A multiple-choice knapsack over column types, exactly

Each column takes one option (an end of its column, qgolog_blocks_optimal_types)
with an integer weight and cost; columns come in types of N equal
columns.  knapsack/6 finds the least sum of costs under a budget on the
sum of weights, in time that depends on the options and their weights,
not on the counts: the LP optimum first, then a search over deviations
from it that provably contains an optimum (the proof is at knapsack/6).
knapsack_window/5 does the same for a window Lo..Hi on the sum of
weights (qgolog_blocks_optimal_destroy: the blocks destroyed lie in a
window), and knapsack_window_lp/4 gives its LP bound alone.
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
        deviation_states(Groups, R, Lambda, Slack, GMax, Final),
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

%   deviation_states(+Groups, +R, +Lambda, +Slack, +GMax, -Final): the
%   search over deviations from R of the proof above, Final a list
%   SumOfDeltas-v(CostChange, GammaSum, Devs), the least cost change per
%   sum of deltas.
deviation_states(Groups, R, Lambda, Slack, GMax, Final) :-
    deviation_items(Groups, R, Lambda, GMax, Items, M),
    DMax is 4 * max(M, 1),
    Window is max(DMax * max(M, 1), Slack + DMax),
    list_to_assoc([0-v(0, 0, [])], S0),
    foldl(group_deviations(Lambda, GMax, Window, DMax), Items, S0, States),
    assoc_to_list(States, Final).

%!  knapsack_window(+Groups:list, +Lo:integer, +Hi:integer, +Target,
%!                  -Result) is det.
%
%   As knapsack/6, with the sum of weights in Lo..Hi (a window, not only
%   a budget), and only choices of cost =< Target counted (Target =
%   `none`: any cost).  Result is found(Cost, Counts) for the least cost
%   (proven, as below), `none` when no choice in the window costs =<
%   Target (proven), or `unknown` when the proof does not apply.
%
%   The LP of the budget Hi first (knapsack/6).  If every hull step fits
%   (Lambda = 0), R is the unconstrained optimum: the answer when its
%   weight is >= Lo; otherwise the weights are mirrored (W' = the type's
%   largest weight - W, so that the window becomes Total - Hi ..
%   Total - Lo) and the mirrored problem is solved, whose LP then stops
%   inside its budget.  With Lambda > 0 the proof of knapsack/6 carries
%   over: if R (weight Hi - Slack) lies in the window, an optimum Z has
%   C(Z) =< C(R), so its deviations have sum delta in 0..Slack and the
%   same counts and Gamma limit (Lambda Slack) hold; if R lies below Lo,
%   sum delta lies in Lo - weight(R)..Slack, again positive and < M,
%   and a Target gives the Gamma limit Target - C(R) + Lambda Slack
%   (without a Target the answer is `unknown`).  The states are then
%   filtered to the window.
knapsack_window(Groups, Lo, Hi, Target, Result) :-
    (   Hi < 0
    ->  Result = none
    ;   window_result(Groups, max(Lo, 0), Hi, Target, mirror, Result0)
    ->  Result = Result0
    ;   Result = unknown
    ).

window_result(Groups, Lo0, Hi, Target, Mirror, Result) :-
    Lo is max(Lo0, 0),
    (   Lo > Hi
    ->  Result = none
    ;   window_result_(Groups, Lo, Hi, Target, Mirror, Result)
    ).

window_result_(Groups, Lo, Hi, Target, Mirror, Result) :-
    maplist(group_hull, Groups, Hulls),
    lp_rounded(Hulls, Hi, R, Lambda, Slack),
    SumR is Hi - Slack,
    foldl(placement_cost(Groups), R, 0, CR),
    (   Lambda =:= 0
    ->  (   SumR >= Lo
        ->  (   within_target(Target, CR)
            ->  Result = found(CR, R)
            ;   Result = none
            )
        ;   Mirror == mirror,
            foldl(mirrored_group, Groups, Groups1, 0, Total),
            Lo1 is Total - Hi,
            Hi1 is Total - Lo,
            window_result(Groups1, Lo1, Hi1, Target, no, Result)
        )
    ;   (   SumR >= Lo
        ->  G1 is Lambda * Slack,
            (   Target == none
            ->  GMax = G1
            ;   GMax is min(G1, Target - CR + Lambda * Slack)
            )
        ;   Target \== none,
            GMax is Target - CR + Lambda * Slack
        ),
        (   GMax < 0
        ->  Result = none
        ;   deviation_states(Groups, R, Lambda, Slack, GMax, Final),
            KLo is Lo - SumR,
            findall(V-Devs,
                    ( member(K-v(V, _, Devs), Final),
                      K =< Slack,
                      K >= KLo,
                      Cost is CR + V,
                      within_target(Target, Cost) ),
                    Cands),
            (   Cands == []
            ->  Result = none
            ;   keysort(Cands, [Best-Devs|_]),
                Cost is CR + Best,
                apply_deviations(Devs, R, Counts),
                Result = found(Cost, Counts)
            )
        )
    ).

%!  knapsack_window_lp(+Groups:list, +Lo:integer, +Hi:integer,
%!                     -Bound) is det.
%
%   Bound is a lower bound on the least cost of knapsack_window/5 (the
%   optimum of its LP, a number, possibly rational), `inf` when no choice
%   lies in the window, or `-inf` when the LP of knapsack_window/5 does
%   not apply (the cheap test a caller uses to skip a knapsack).

knapsack_window_lp(Groups, Lo, Hi, Bound) :-
    (   Hi < 0
    ->  Bound = inf
    ;   window_lp(Groups, max(Lo, 0), Hi, mirror, Bound0)
    ->  Bound = Bound0
    ;   Bound = -inf
    ).

window_lp(Groups, Lo0, Hi, Mirror, Bound) :-
    Lo is max(Lo0, 0),
    (   Lo > Hi
    ->  Bound = inf
    ;   window_lp_(Groups, Lo, Hi, Mirror, Bound)
    ).

window_lp_(Groups, Lo, Hi, Mirror, Bound) :-
    maplist(group_hull, Groups, Hulls),
    lp_rounded(Hulls, Hi, R, Lambda, Slack),
    SumR is Hi - Slack,
    foldl(placement_cost(Groups), R, 0, CR),
    (   Lambda =:= 0
    ->  (   SumR >= Lo
        ->  Bound = CR
        ;   Mirror == mirror,
            foldl(mirrored_group, Groups, Groups1, 0, Total),
            Lo1 is Total - Hi,
            Hi1 is Total - Lo,
            window_lp(Groups1, Lo1, Hi1, no, Bound)
        )
    ;   Bound is CR - Lambda * Slack
    ).

within_target(none, _) :- !.
within_target(Target, Cost) :-
    Cost =< Target.

%   The group with its weights mirrored: W' = largest W - W.
mirrored_group(g(Id, N, Opts), g(Id, N, Opts1), T0, T) :-
    aggregate_all(max(W), member(o(_, W, _), Opts), Max),
    findall(o(E, W1, C), ( member(o(E, W, C), Opts), W1 is Max - W ), Opts1),
    T is T0 + N * Max.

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
    (   improved_state(S0, K-V-G, Delta-DC-Gamma, GMax, Window, K1-V1-G1)
    ->  append(New, Devs, Devs1),
        put_assoc(K1, S0, v(V1, G1, Devs1), S)
    ;   S = S0
    ).

%   improved_state(+States, +K-V-G, +Delta-DC-Gamma, +GMax, +Window,
%                  -K1-V1-G1): the state K-V-G moved by a deviation of
%   weight Delta, cost DC and slack use Gamma stays within the window
%   and the slack and beats what States holds at K1 (or K1 is new).
improved_state(S0, K-V-G, Delta-DC-Gamma, GMax, Window, K1-V1-G1) :-
    K1 is K + Delta,
    G1 is G + Gamma,
    V1 is V + DC,
    abs(K1) =< Window,
    G1 =< GMax,
    (   get_assoc(K1, S0, v(VOld, _, _))
    ->  V1 < VOld
    ;   true
    ).

%   Rounds of one more deviation each.  A state that did not change in
%   a round gives in the next round exactly the extensions it gave in
%   this one (already applied or beaten), so each round extends only the
%   states the round before changed (the first round: all of them).
add_deviations(Cap, Id, O, Ts, Lambda, GMax, Window, S0, S) :-
    assoc_to_list(S0, Front),
    add_rounds(Cap, Front, Id, O, Ts, Lambda, GMax, Window, S0, S).

add_rounds(Cap, Front, Id, O, Ts, Lambda, GMax, Window, S0, S) :-
    (   ( Cap =:= 0 ; Front == [] )
    ->  S = S0
    ;   foldl(extend_state(Id, O, Ts, GMax, Window), Front, S0-[], S1-Keys),
        sort(Keys, Changed),
        findall(K-V, ( member(K, Changed), get_assoc(K, S1, V) ), Front1),
        Cap1 is Cap - 1,
        add_rounds(Cap1, Front1, Id, O, Ts, Lambda, GMax, Window, S1, S)
    ).

extend_state(Id, O, Ts, GMax, Window, K-v(V, G, Devs), Acc0, Acc) :-
    foldl(extend_one(Id, O, K, V, G, Devs, GMax, Window), Ts, Acc0, Acc).

extend_one(Id, O, K, V, G, Devs, GMax, Window, t(E, Delta, DC, Gamma),
           S0-C0, S-C) :-
    (   improved_state(S0, K-V-G, Delta-DC-Gamma, GMax, Window, K1-V1-G1)
    ->  put_assoc(K1, S0, v(V1, G1, [Id-O-E|Devs]), S),
        C = [K1|C0]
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

