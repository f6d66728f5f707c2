:- module(qgolog_blocks_optimal_types,
          [ types_plan/5,               % +Scale, +Observed, +Goal, -Plan, -Key
            types_lower_bound/4,        % +Scale, +Observed, +Goal, -Key
            runs_moves/4                % +TakeRuns, +PutRuns, -Moves, ?Tail
          ]).

/** <module> Closest situations and shortest plans over column types

Columns with the same observed quality and the same goal quality are
interchangeable: they start in the same belief, have the same automaton
(qgolog_blocks_belief_table) and the same closeness to their goal.  This
module reasons over these *types* (at most Q x Q of them, 16 on the
paper's scale) and their counts, never over single columns, apart from
reading the input and writing the plan: its work is linear in the
columns, plus a search whose size depends on the scale, not on the
columns.

**Ends.**  For a type, an *end* is a belief its column can reach (a
position and, at a tie between two qualities, a main belief).  Every end
e has its closeness c(F, D) to the goal, its change of position Dl, the
fewest takes T(e) of any word that ends there, and possibly a *word*:
a word of at most one turn (nothing, t^a, p^b, t^a p^b, p^b t^a) that
ends there with exactly T(e) takes and the fewest puts P(e) of any word
that ends there, absorbing none.

**The lower bound (every plan).**  Let a plan of L moves end with column
i in end e_i.  Every take removes a block from one column and every put
that is not absorbed at the top adds one to another, so S = sum Dl(e_i)
=< 0; and L, the number of takes, is >= sum T(e_i).  So k(F, D, L) of
every plan is at least (standard order) the optimum of the relaxation

    minimise  sum over columns of (F(e_i), D(e_i), T(e_i))   (in that order)
    subject to  sum Dl(e_i) =< 0,

a multiple-choice knapsack: one option per column, weight Dl - the
type's least Dl, budget minus the sum of the least Dls.  Its cost is
the one number W1 F + W2 D + T (W1, W2 larger than any D, T sum), and
knapsack/6 solves it exactly over the types with their counts: the LP
optimum (per type the lower convex hull of its options, the steps of
all hulls in order of saving per unit of weight), rounded down, then a
search over the deviations from it that provably contains an optimum
(its comment has the proof; the search's size depends on the largest
weight, at most twice the top position, not on the counts).

**The plan (meets the bound).**  The same knapsack with only the ends
that have a word and with sum Dl = 0 (no block destroyed) is searched
for a choice whose cost equals the bound.  Its words have sum T(e) takes
and as many puts (each word's puts minus takes is its Dl), so the plan
has L = sum T(e) moves and the bound's closeness.  The words interleave
iff the takes-first words (t^a p^b, a two-machine flow shop of takes
then puts) and the puts-first words (p^b t^a) each have a Johnson
makespan of at most L (qgolog_blocks_words explains why); the plan pairs
the take sequence tp-takes, t-takes, pt-takes with the put sequence
pt-puts, p-puts, tp-puts.  Such a plan meets a lower bound that holds
for every plan, so it is optimal.

**Not covered.**  types_plan/5 fails when no such plan meets the bound:
when blocks must be destroyed (the bound allows S < 0 without asking how;
the plan never destroys), when a column needs a word of two turns or a
lender's word with more letters than its end needs, or when the words do
not interleave.  qgolog_blocks_optimal then falls back on its exact
per-column methods (words up to 64 columns, joint search up to 8); of
3,600 seeded random cases of 2-5 columns on 1-6 wide scales, about half
are covered, and every covered one equals brute force.

    ?- paper_scale(S), types_plan(S, [small,small,medium,zero],
                                  [large,large,large,small], P, K).
    K = k(2, 6, 6).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/plan_bound), [belief_distances/5]).
:- use_module(library(qgolog/blocks/words), [johnson_makespan/2]).

%!  types_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!             -Plan:list, -Key) is semidet.
%
%   Plan is a shortest plan to a closest situation and Key =
%   k(Failing, Distance, Moves) its end; succeeds only when the plan
%   meets the lower bound of types_lower_bound/4 (so it is optimal),
%   fails otherwise.  The input is trusted (qgolog_blocks_optimal checks it).

types_plan(Scale, Observed, Goal, Plan, Key) :-
    column_types(Scale, Observed, Goal, Types),
    program_weights(Scale, Types, Weights),
    bound_key(Types, Weights, Bound),
    plan_counts(Types, Weights, Bound, Counts),
    counts_words(Types, Counts, Words, L),
    Bound = k(_, _, L),
    interleave_ok(Words, L),
    words_moves(Words, Plan),
    Key = Bound.

%!  types_lower_bound(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                    -Key) is det.
%
%   Key = k(Failing, Distance, Moves) is the optimum of the integer
%   program B of the module comment: a lower bound, in standard order,
%   on the closeness and length of every plan's end.

types_lower_bound(Scale, Observed, Goal, Key) :-
    column_types(Scale, Observed, Goal, Types),
    program_weights(Scale, Types, Weights),
    bound_key(Types, Weights, Key).

%   ---------------------------------------------------------------
%   Types and their ends
%   ---------------------------------------------------------------

%   Types: ty(Id, Count, Start, Indices, Ends), Ends a list of
%   e(Id, F, D, Dl, T, Word), Word = w(Shape, T, P) or none.
column_types(Scale, Observed, Goal, Types) :-
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    numlist(1, NQ, Is),
    pairs_keys_values(NameIs, Names, Is),
    list_to_assoc(NameIs, IndexOf),
    NameTerm =.. [names|Names],
    foldl(keyed_column(IndexOf, NQ), Observed, Goal, Keyed, 1, _),
    keysort(Keyed, Sorted),
    group_pairs_by_key(Sorted, Groups0),
    maplist(code_type(NQ, NameTerm), Groups0, Groups),
    foldl(type_data(Scale), Groups, Types, 1, _).

%   A column keyed by its type's code IQ * NQ + IG (quality indices), so
%   that grouping the columns sorts integers.
keyed_column(IndexOf, NQ, Q, G, Code-I, I, I1) :-
    get_assoc(Q, IndexOf, IQ),
    get_assoc(G, IndexOf, IG),
    Code is (IQ - 1) * NQ + IG,
    I1 is I + 1.

code_type(NQ, NameTerm, Code-Is, (Q-G)-Is) :-
    IQ is (Code - 1) // NQ + 1,
    IG is (Code - 1) mod NQ + 1,
    arg(IQ, NameTerm, Q),
    arg(IG, NameTerm, G).

type_data(Scale, (Q-G)-Is, ty(Id, N, S, Is, Ends), Id, Id1) :-
    Id1 is Id + 1,
    length(Is, N),
    observed_belief(Scale, Q, B0),
    B0 = pb(S, _),
    belief_table(Scale, [G], [B0], table(Trans, Close)),
    take_chain(Trans, B0, Down),
    put_chain(Trans, B0, Up),
    belief_distances(Trans, B0, 1, 0, ByT),
    belief_distances(Trans, B0, 0, 1, ByP),
    assoc_to_list(ByT, Pairs),
    Chains = chains(Trans, B0, Down, Up),
    foldl(end_data(Chains, Close, G, S, ByP), Pairs, Ends, 1, _).

end_data(Chains, Close, G, S, ByP, B-T, e(Id, F, D, Dl, T, Word), Id, Id1) :-
    Id1 is Id + 1,
    get_assoc(B, ByP, P),
    get_assoc(G-B, Close, c(F, D)),
    B = pb(Pos, _),
    Dl is Pos - S,
    (   end_word(Chains, B, T, P, Shape)
    ->  Word = w(Shape, T, P)
    ;   Word = none
    ).

%   A word of at most one turn from the start to B with exactly T takes
%   and P puts, no put absorbed.
end_word(chains(Trans, B0, Down, Up), B, T, P, Shape) :-
    (   T =:= 0, P =:= 0, B == B0, Shape = n
    ;   P =:= 0, T > 0, nth1(T, Down, B1), B1 == B, Shape = t
    ;   T =:= 0, P > 0, nth1(P, Up, B1), B1 == B, Shape = p
    ;   T > 0, P > 0, nth1(T, Down, BT),
        put_chain(Trans, BT, UpT), nth1(P, UpT, B1), B1 == B, Shape = tp
    ;   T > 0, P > 0, nth1(P, Up, BP),
        take_chain(Trans, BP, DownP), nth1(T, DownP, B1), B1 == B,
        Shape = pt
    ),
    !.

%   The beliefs after 1, 2, ... takes while takes are possible.
take_chain(Trans, B0, Bs) :-
    get_assoc(B0, Trans, t(B1, _)),
    (   B1 == none
    ->  Bs = []
    ;   Bs = [B1|Bs1],
        take_chain(Trans, B1, Bs1)
    ).

%   The beliefs after 1, 2, ... puts until the top (no absorbed put).
put_chain(Trans, B0, Bs) :-
    get_assoc(B0, Trans, t(_, B1)),
    (   B1 == B0
    ->  Bs = []
    ;   Bs = [B1|Bs1],
        put_chain(Trans, B1, Bs1)
    ).

%   ---------------------------------------------------------------
%   The knapsack over types
%   ---------------------------------------------------------------

%   w(W1, W2): W2 is larger than any L, W1 larger than W2 times any D,
%   so that W1 F + W2 D + L orders plans as k(F, D, L) does.
program_weights(Scale, Types, w(W1, W2)) :-
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    foldl(type_count, Types, 0, N),
    scale_granularity(Scale, G),
    TopPos is G * (NQ - 1),
    W2 is N * (TopPos + 1) + 1,
    W1 is (N * NQ + 1) * W2.

type_count(ty(_, N, _, _, _), N0, N1) :-
    N1 is N0 + N.

%   groups(+Which, +Types, +Weights, -Groups, -Budget): per type
%   g(Id, N, Options), Options o(E, W, C) with weight W = Dl - the type's
%   least Dl and cost C = W1 F + W2 D + T; Budget = - sum N * least Dl,
%   so that sum Dl =< 0 iff sum W =< Budget.  Which = bound (all ends)
%   or plan (ends with a buildable word).
groups(Which, Types, w(W1, W2), Groups, Budget) :-
    foldl(type_group(Which, W1, W2), Types, Groups, 0, Budget).

type_group(Which, W1, W2, ty(Id, N, _, _, Ends), g(Id, N, Opts), B0, B) :-
    include(end_in(Which), Ends, Used),
    Used \== [],
    foldl(min_dl, Ends, 1000000000, MinDl),
    findall(o(E, W, C),
            ( member(e(E, F, D, Dl, T, _), Used),
              W is Dl - MinDl,
              C is W1 * F + W2 * D + T ),
            Opts),
    B is B0 - N * MinDl.

min_dl(e(_, _, _, Dl, _, _), M0, M) :-
    M is min(M0, Dl).

end_in(bound, _).
end_in(plan, e(_, _, _, _, _, Word)) :-
    Word \== none.

%   The lower bound: the optimum of the relaxation sum Dl =< 0, L >= sum
%   of the fewest takes (points 1 and 3 of the module comment).
bound_key(Types, Weights, Key) :-
    groups(bound, Types, Weights, Groups, Budget),
    knapsack(le, Groups, Budget, none, Cost, _),
    cost_key(Weights, Cost, Key).

cost_key(w(W1, W2), Cost, k(F, D, L)) :-
    F is Cost // W1,
    R is Cost mod W1,
    D is R // W2,
    L is R mod W2.

key_cost(w(W1, W2), k(F, D, L), Cost) :-
    Cost is W1 * F + W2 * D + L.

%   knapsack(+Mode, +Groups, +Budget, +Target, -Cost, -Counts): the least
%   sum of costs, one option per column, with sum of weights =< Budget
%   (Mode = le) or = Budget (Mode = eq, searched only for a cost =<
%   Target); Counts a list of Id-E-Count.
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

%   The plan: buildable words, sum Dl = 0 (no block destroyed), meeting
%   the bound.
plan_counts(Types, Weights, Bound, Pos) :-
    groups(plan, Types, Weights, Groups, Budget),
    length(Groups, NG),
    length(Types, NG),
    key_cost(Weights, Bound, Target),
    knapsack(eq, Groups, Budget, Target, Cost, Counts),
    Cost =:= Target,
    findall(x(Id, E)-End-Cnt,
            ( member(Id-E-Cnt, Counts),
              Cnt > 0,
              memberchk(ty(Id, _, _, _, Ends), Types),
              End = e(E, _, _, _, _, _),
              memberchk(End, Ends) ),
            Pos).

%   ---------------------------------------------------------------
%   Words of the columns, interleaved
%   ---------------------------------------------------------------

%   Words: w(Column, Shape, Takes, Puts) per column with letters; L the
%   takes in all (= the puts).
counts_words(Types, Pos, Words, L) :-
    foldl(type_words(Pos), Types, Words0-0, []-L),
    exclude(empty_word, Words0, Words).

empty_word(w(_, n, _, _)).

type_words(Pos, ty(Id, _, _, Is, _), W0-L0, W-L) :-
    findall(C-w(Shape, T, P),
            member(x(Id, _)-e(_, _, _, _, _, w(Shape, T, P))-C, Pos),
            Groups),
    foldl(group_words, Groups, Is-W0-L0, []-W-L).

group_words(C-w(Shape, T, P), Is0-W0-L0, Is-W-L) :-
    length(Front, C),
    append(Front, Is, Is0),
    foldl(column_word(Shape, T, P), Front, W0, W),
    L is L0 + C * T.

column_word(Shape, T, P, I, [w(I, Shape, T, P)|W], W).

interleave_ok(Words, L) :-
    findall(A-B, member(w(_, tp, A, B), Words), TP),
    johnson_makespan(TP, JT),
    JT =< L,
    findall(B-A, member(w(_, pt, A, B), Words), PT),
    johnson_makespan(PT, JP),
    JP =< L.

%   The take sequence: tp-takes, t-takes, pt-takes; the put sequence:
%   pt-puts, p-puts, tp-puts; tp and pt words in Johnson's order.  Both
%   are lists of runs Column-Count (one per word), zipped into moves.
words_moves(Words, Plan) :-
    partition(shape_is(tp), Words, TP0, Rest1),
    partition(shape_is(pt), Rest1, PT0, Rest2),
    partition(shape_is(t), Rest2, Ts, Ps),
    johnson_words(TP0, take_first, TP),
    johnson_words(PT0, put_first, PT),
    runs(TP, takes, Takes, Takes1),
    runs(Ts, takes, Takes1, Takes2),
    runs(PT, takes, Takes2, []),
    runs(PT, puts, Puts, Puts1),
    runs(Ps, puts, Puts1, Puts2),
    runs(TP, puts, Puts2, []),
    runs_moves(Takes, Puts, Plan, []).

shape_is(S, w(_, S, _, _)).

johnson_words(Words, Kind, Ordered) :-
    partition(first_shorter(Kind), Words, Early0, Late0),
    map_list_to_pairs(first_op(Kind), Early0, EK),
    keysort(EK, EarlyK),
    pairs_values(EarlyK, Early),
    map_list_to_pairs(second_op_desc(Kind), Late0, LK),
    keysort(LK, LateK),
    pairs_values(LateK, Late),
    append(Early, Late, Ordered).

first_shorter(take_first, w(_, _, T, P)) :- T < P.
first_shorter(put_first, w(_, _, T, P)) :- P < T.

first_op(take_first, w(_, _, T, _), T).
first_op(put_first, w(_, _, _, P), P).

second_op_desc(take_first, w(_, _, _, P), K) :- K is -P.
second_op_desc(put_first, w(_, _, T, _), K) :- K is -T.

runs([], _, L, L).
runs([w(I, _, T, P)|Ws], Kind, L0, L) :-
    (   Kind == takes
    ->  N = T
    ;   N = P
    ),
    (   N =:= 0
    ->  L0 = L1
    ;   L0 = [I-N|L1]
    ),
    runs(Ws, Kind, L1, L).

%!  runs_moves(+TakeRuns:list(pair), +PutRuns:list(pair), -Moves:list,
%!             ?Tail:list) is det.
%
%   Moves (a difference list ending in Tail) pairs the K-th take with the
%   K-th put: TakeRuns and PutRuns are lists of Column-Count, a column
%   repeated Count times, with the same number of letters in all.

runs_moves([], [], Moves, Moves).
runs_moves([X-NX|Xs], [Y-NY|Ys], Moves0, Moves) :-
    N is min(NX, NY),
    same_moves(N, X, Y, Moves0, Moves1),
    NX1 is NX - N,
    NY1 is NY - N,
    rest_run(NX1, X, Xs, Xs1),
    rest_run(NY1, Y, Ys, Ys1),
    runs_moves(Xs1, Ys1, Moves1, Moves).

rest_run(0, _, Rs, Rs) :- !.
rest_run(N, I, Rs, [I-N|Rs]).

same_moves(N, X, Y, Moves0, Moves) :-
    (   N =:= 0
    ->  Moves0 = Moves
    ;   Moves0 = [move(X, Y)|Moves1],
        N1 is N - 1,
        same_moves(N1, X, Y, Moves1, Moves)
    ).

