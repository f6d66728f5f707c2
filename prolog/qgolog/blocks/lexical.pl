:- module(qgolog_blocks_lexical,
          [ lexical_plan/5,             % +Scale, +Observed, +Goal, -Plan, -Reached
            lexical_plan/6,             % +Scale, +Observed, +Goal, -Plan, -Reached, -Stats
            lexical_context/2,          % +Scale, -Context
            lexical_plan_in/7           % +Context, +Observed, +Goal, +Best, +Method, -Plan, -Stats
          ]).

/** <module> The paper's planner, exact: the lexical-first shortest plan

The paper's robot runs the plan that breadth-first search finds when it
tries `move(1,2)`, `move(1,3)`, ..., `move(2,1)`, ... in that order: the
shortest plan that comes first in lexical order of its moves (DESIGN.md;
it reproduces the paper's Tables 3-5).  When the goal cannot be reached,
the plan leads to the *closest* situation: most columns whose goal test
holds, then the smallest sum of quality-index distances between main
belief and goal, then the fewest moves, and among those plans the first
in lexical order.  This module returns exactly that plan, fast.

**Target and length.**  qgolog_blocks_optimal answers, in the columns'
own terms, how close the goal can be reached (Failing-Distance) and how
many moves that takes at least (L).  The target set is every joint
belief with that closeness.  The lower bound of qgolog_blocks_plan_bound
(or, when its closeness differs, a cheap bound below) gives the first
length tried.

**Lexical descent.**  A depth-first search in lexical order of moves with
a budget of R moves: at each situation, take the first move after which
the target is still reachable within the budget left.  The first plan
found with budget R is the lexically first plan of length R; the budget
starts at the lower bound and grows by one until a plan is found, so a
failed budget proves that no shorter plan exists and the plan is the
lexical-first *shortest* one.  A situation is dropped when an admissible
lower bound on its remaining moves (needed takes, needed puts, blocks
that must be destroyed at the top and the column that must rise to the
top to destroy them) exceeds the budget left, or when it already failed
with at least that budget.  Failures are remembered under the multiset
of the columns' (goal, belief): columns with the same goal and belief
are interchangeable for how far the target is, although not for the
lexical order of the moves, so only the memory, not the order, is
reduced by symmetry.

    ?- paper_scale(S), lexical_plan(S, [medium,small,zero,large,medium],
                                     [small,small,medium,medium,small], P, R).
    P = [move(1,2), move(1,3), move(1,3), move(4,3), move(4,3), move(4,3),
         move(5,3), move(5,3), move(5,3)],
    R = true.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/optimal)).

:- multifile prolog:message//1.

%!  lexical_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!               -Plan:list, -Reached:boolean) is det.
%
%   Plan is the shortest list of move(From, To) that comes first in
%   lexical order of moves and after which every column's goal test
%   holds (Reached = true); if there is none, the lexical-first shortest
%   plan to the closest reachable situation (Reached = false).
%
%   @error qgolog(column_count_mismatch(NObserved, NGoal)) if the lists
%          differ in length.
%   @error qgolog(unknown_quality(Q, Names)) for a quality not on Scale.
%   @error qgolog(not_paper_scale(Name, Why)) for a scale unfit for the
%          paper model.
%   @error qgolog(lexical_too_many_columns(N, Max)) for more than 12
%          columns.
%   @error qgolog(lexical_scale_too_large(Top, Max)) for a scale whose
%          top count is above 100.

lexical_plan(Scale, Observed, Goal, Plan, Reached) :-
    lexical_plan(Scale, Observed, Goal, Plan, Reached, _).

%!  lexical_plan(+Scale, +Observed, +Goal, -Plan, -Reached, -Stats) is det.
%
%   As lexical_plan/5; Stats is a dict `_{nodes:N, budgets:B,
%   closeness:F-D}`: N situations expanded by the lexical descent, B the
%   budgets tried (1 when the lower bound is the plan's length), F-D the
%   failing columns and the sum of distances at the end of the plan.

lexical_plan(Scale, Observed, Goal, Plan, Reached, Stats) :-
    must_be(list, Observed),
    length(Observed, N),
    max_columns(Max),
    (   N =< Max
    ->  true
    ;   throw(error(qgolog(lexical_too_many_columns(N, Max)), _))
    ),
    lexical_scale_check(Scale),
    optimal_plan(Scale, Observed, Goal, Best, Reached0, Method),
    lexical_context(Scale, SC),
    lexical_plan_in(SC, Observed, Goal, Best, Method, Plan0, Stats0),
    Plan = Plan0,
    Reached = Reached0,
    Stats = Stats0.

%   The most columns the lexical descent plans: it tries the moves
%   between every two columns at each step, and its bound splits the
%   closeness over the columns; beyond 12 columns an unreachable goal
%   may take minutes (16 columns: up to 67 s measured).
max_columns(12).

%   The largest top count of a scale the lexical descent plans on: its
%   context tabulates figures for every pair of belief positions, which
%   grows about as the cube of the positions (top count 100: 2 s; 1,000:
%   more than a minute).
max_top_count(100).

lexical_scale_check(Scale) :-
    scale_top_count(Scale, Top),
    max_top_count(Max),
    (   Top =< Max
    ->  true
    ;   throw(error(qgolog(lexical_scale_too_large(Top, Max)), _))
    ).

%!  lexical_context(+Scale, -Context) is det.
%
%   The figures of every belief and goal quality of Scale that the
%   lexical descent needs, computed once for many plans
%   (lexical_plan_in/7; the experiments build it once per run).  Not
%   tabled: a tabled context answered in the web server's worker
%   threads crashed SWI-Prolog 9.0.4's garbage collector (3 of 8 runs
%   of test/test_load.pl; none without the table).  Building it takes
%   about 40 ms on the paper's scale.

lexical_context(Scale, SC) :-
    lexical_scale_check(Scale),
    scale_quality_names(Scale, Names),
    maplist(observed_belief(Scale), Names, Bs0),
    scale_context(Scale, Bs0, Names, SC).

%!  lexical_plan_in(+Context, +Observed, +Goal, +Best, +Method, -Plan,
%!                  -Stats) is det.
%
%   As lexical_plan/6, in a Context of lexical_context/2, with Best and
%   Method the plan and method of qgolog_blocks_optimal:optimal_plan/6
%   for Observed and Goal (checked input).

lexical_plan_in(SC, Observed, Goal, Best, Method, Plan, Stats) :-
    SC = sc(Scale, Index, _, _, _, _, _),
    maplist(observed_belief(Scale), Observed, Bs0),
    maplist(belief_id(Index), Bs0, Ids0),
    length(Best, Length),
    pair_context(SC, Goal, F-D, Ctx),
    replay(Best, Ctx, Ids0, IdsEnd),
    end_closeness(Ctx, IdsEnd, F-D),
    first_budget(Method, Ctx, Ids0, Length, R0),
    Counter = nodes(0),
    setup_call_cleanup(
        trie_new(Dead),
        budgets(R0, Length, Ctx, Dead, Counter, Ids0, Plan, 1, Budgets),
        trie_destroy(Dead)),
    arg(1, Counter, Nodes),
    Stats = _{nodes:Nodes, budgets:Budgets, closeness:F-D}.

%   The first budget tried.  The optimal planner proves its length
%   minimal for every method but `absorbing` (DESIGN.md, optimal.pl), so
%   then the lexical descent needs only that budget; for `absorbing` the
%   budgets grow from the descent's own lower bound, and a failed budget
%   proves that no shorter plan exists.
first_budget(Method, Ctx, Ids0, Length, R0) :-
    (   Method \== absorbing
    ->  R0 = Length
    ;   state_lower(Ctx, Ids0, H0),
        R0 is min(Length, H0)
    ).

%   The optimal plan's end, replayed on belief ids.
replay([], _, Ids, Ids).
replay([move(X, Y)|Ms], Ctx, Ids0, Ids) :-
    arg(3, Ctx, TakeT),
    arg(4, Ctx, PutT),
    nth1(X, Ids0, BX),
    arg(BX, TakeT, TX),
    TX > 0,
    nth1(Y, Ids0, BY),
    arg(BY, PutT, PY),
    set_two(Ids0, 1, X, TX, Y, PY, Ids1),
    replay(Ms, Ctx, Ids1, Ids).

end_closeness(Ctx, Ids, F-D) :-
    arg(5, Ctx, Close),
    foldl(add_close, Close, Ids, 0-0, F-D).

%   Budgets R0, R0+1, ..., Max: the first that admits a plan.  Max, the
%   optimal planner's length, always does.
budgets(R, Max, Ctx, Dead, Counter, Ids0, Plan, B, Budgets) :-
    (   descent(Ctx, Dead, Counter, Ids0, R, Plan0)
    ->  Plan = Plan0,
        Budgets = B
    ;   R < Max
    ->  R1 is R + 1,
        B1 is B + 1,
        budgets(R1, Max, Ctx, Dead, Counter, Ids0, Plan, B1, Budgets)
    ;   throw(error(qgolog(lexical_no_plan(Max)), _))
    ).

%   ---------------------------------------------------------------
%   The context: beliefs numbered 1..K, per-goal column figures
%   ---------------------------------------------------------------

%   sc(Scale, Index, TakeT, PutT, Top, K, Goals): the beliefs reachable
%   from the start beliefs, numbered 1..K (Index: assoc belief -> id);
%   TakeT, PutT: terms of arity K with the id after a take (0:
%   impossible) and after a put; Top the top position; Goals a list of
%   Quality-g(Number, Close, Outcomes) for the goal qualities, Close a
%   term of arity K with k(Fail, Dist) of each belief for that goal and
%   Outcomes its outcomes (goal_outcomes/5).
scale_context(Scale, Bs0, GoalSet, sc(Scale, Index, TakeT, PutT, Top, K, Goals)) :-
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
    TopBelief = pb(Top, TopQuality),
    length(GoalSet, NG),
    NG1 is NG - 1,
    numlist(0, NG1, GoalNumbers),
    maplist(goal_entry(Scale, Trans, Beliefs, TopBelief), GoalSet, GoalNumbers,
            Goals).

goal_entry(Scale, Trans, Beliefs, TopBelief, Goal, Number,
           Goal-g(Number, Close, Outcomes)) :-
    goal_close(Scale, Beliefs, Goal, Close),
    goal_outcomes(Trans, Beliefs, TopBelief, Close, Outcomes).

%   ctx(N, Index, TakeT, PutT, Close, Codes-Base, Top, Target, ColumnOutcomes)
%   for the columns' goals: Close per column; Codes: per column its
%   goal's number times K+1, and Base the number of such codes (for the
%   symmetric key); Target = F-D (set after the optimal plan's end is
%   known); ColumnOutcomes: per column the outcomes of its goal.
pair_context(sc(_, Index, TakeT, PutT, Top, K, Goals), Goal, Target, Ctx) :-
    length(Goal, N),
    length(Goals, NG),
    Base is NG * (K + 1),
    maplist(column_entry(Goals, K), Goal, Close, Codes, ColumnOutcomes),
    Ctx = ctx(N, Index, TakeT, PutT, Close, Codes-Base, Top, Target,
              ColumnOutcomes).

column_entry(Goals, K, G, Close, Code, Outcomes) :-
    memberchk(G-g(Number, Close, Outcomes), Goals),
    Code is Number * (K + 1).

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

%   The outcomes of a column with goal Goal: o(Fail, Dist, Term), one
%   per closeness Fail-Dist that some belief has, with Term giving, for
%   every belief B, c(NeedTake, NeedPut, Pos, High, Low, Up, Down):
%   the fewest takes and the fewest puts of any walk of the column from
%   B into the outcome's beliefs, B's position, the highest and lowest
%   position of the outcome's beliefs, the fewest puts from B to the
%   top belief and the fewest takes from the top belief into the
%   outcome (`inf` when there is no such walk).
goal_outcomes(Trans, Beliefs, TopBelief, Close, Outcomes) :-
    Close =.. [k|Ks],
    sort(Ks, Kinds),
    length(Beliefs, N),
    maplist(walk_costs(Trans, puts, [TopBelief], N), Beliefs, Ups),
    maplist(kind_outcome(Trans, Beliefs, Ks, TopBelief, Ups), Kinds, Outcomes).

kind_outcome(Trans, Beliefs, Ks, TopBelief, Ups, k(F, D), o(F, D, Term)) :-
    pairs_keys_values(BKs, Beliefs, Ks),
    findall(B, member(B-k(F, D), BKs), Set),
    findall(P, member(pb(P, _), Set), Ps),
    min_list(Ps, Low),
    max_list(Ps, High),
    length(Beliefs, N),
    walk_costs(Trans, takes, Set, N, TopBelief, Down),
    maplist(belief_need(Trans, Set, N, Low, High, Down), Beliefs, Ups, Cs),
    Term =.. [c|Cs].

belief_need(Trans, Set, N, Low, High, Down, B, Up,
            c(NT, NP, P, High, Low, Up, Down)) :-
    B = pb(P, _),
    walk_costs(Trans, takes, Set, N, B, NT),
    walk_costs(Trans, puts, Set, N, B, NP).

%   walk_costs(+Trans, +Letter, +Set, +N, +B, -Cost): the fewest Letters
%   (takes or puts) on a walk of one column from B into Set; `inf` when
%   Set cannot be reached.  Bellman-Ford over the N beliefs.
walk_costs(Trans, Letter, Set, N, B, Cost) :-
    (   memberchk(B, Set)
    ->  Cost = 0
    ;   walk_rounds(N, Trans, Letter, Set, [B-0], [B-0], Costs),
        aggregate_all(min(C), ( member(S-C, Costs), memberchk(S, Set) ), Cost0),
        (   number(Cost0)
        ->  Cost = Cost0
        ;   Cost = inf
        )
    ).

%   Relax the costs of the beliefs reached from B, N rounds at most.
walk_rounds(Round, Trans, Letter, Set, Front, Costs0, Costs) :-
    (   ( Round =:= 0 ; Front == [] )
    ->  Costs = Costs0
    ;   findall(S1-C1,
                ( member(S-C, Front),
                  get_assoc(S, Trans, t(BT, BP)),
                  (   BT \== none,
                      S1 = BT,
                      (   Letter == takes -> C1 is C + 1 ; C1 = C )
                  ;   S1 = BP,
                      (   Letter == puts -> C1 is C + 1 ; C1 = C )
                  )
                ),
                Steps),
        improved(Steps, Costs0, Costs1, Better),
        Round1 is Round - 1,
        walk_rounds(Round1, Trans, Letter, Set, Better, Costs1, Costs)
    ).

improved([], Costs, Costs, []).
improved([S-C|Steps], Costs0, Costs, Better) :-
    (   memberchk(S-C0, Costs0),
        C0 =< C
    ->  improved(Steps, Costs0, Costs, Better)
    ;   ( selectchk(S-_, Costs0, Costs1) -> true ; Costs1 = Costs0 ),
        Better = [S-C|Better1],
        improved(Steps, [S-C|Costs1], Costs, Better1)
    ).

belief_id(Index, B, Id) :-
    get_assoc(B, Index, Id).

%   ---------------------------------------------------------------
%   The descent
%   ---------------------------------------------------------------

%   descent(+Ctx, +Dead, +Counter, +Ids, +R, -Plan): Plan is the
%   lexically first plan of at most R moves from Ids to the target.
descent(Ctx, Dead, Counter, Ids, R, Plan) :-
    (   on_target(Ctx, Ids)
    ->  Plan = []
    ;   R > 0,
        within_budget(Ctx, Ids, R),
        state_key(Ctx, Ids, Key),
        \+ ( trie_lookup(Dead, Key, RDead), RDead >= R ),
        arg(1, Counter, N0),
        N1 is N0 + 1,
        nb_setarg(1, Counter, N1),
        R1 is R - 1,
        (   lexical_move(Ctx, Ids, Move, Ids1),
            descent(Ctx, Dead, Counter, Ids1, R1, Plan1)
        ->  Plan = [Move|Plan1]
        ;   trie_update(Dead, Key, R),
            fail
        )
    ).

%   The possible moves in lexical order, with the ids after each.
lexical_move(Ctx, Ids, move(X, Y), Ids1) :-
    Ctx = ctx(N, _, TakeT, PutT, _, _, _, _, _),
    between(1, N, X),
    nth1(X, Ids, BX),
    arg(BX, TakeT, TX),
    TX > 0,
    between(1, N, Y),
    Y =\= X,
    nth1(Y, Ids, BY),
    arg(BY, PutT, PY),
    set_two(Ids, 1, X, TX, Y, PY, Ids1).

set_two([], _, _, _, _, _, []).
set_two([B|Bs], I, X, BX, Y, BY, [B1|Bs1]) :-
    (   I =:= X
    ->  B1 = BX
    ;   I =:= Y
    ->  B1 = BY
    ;   B1 = B
    ),
    I1 is I + 1,
    set_two(Bs, I1, X, BX, Y, BY, Bs1).

%   The multiset of the columns' (goal, belief), as one integer.
state_key(Ctx, Ids, Key) :-
    arg(6, Ctx, Codes-Base),
    maplist(plus, Codes, Ids, Cs),
    msort(Cs, Sorted),
    foldl(key_digit(Base), Sorted, 0, Key).

key_digit(Base, C, K0, K) :-
    K is K0 * Base + C.

on_target(Ctx, Ids) :-
    arg(5, Ctx, Close),
    arg(8, Ctx, F-D),
    foldl(add_close, Close, Ids, 0-0, F-D).

add_close(Term, Id, F0-D0, F-D) :-
    arg(Id, Term, k(F1, D1)),
    F is F0 + F1,
    D is D0 + D1.

%   An admissible lower bound on the moves from a situation to the
%   target: the least, over the ways to make the target's closeness
%   from per-column outcomes (each an interval Low..High of end
%   positions), of a bound for reaching those intervals.  Every column
%   must end inside its interval, so the plan has at least the needed
%   takes and the needed puts.  When the positions sum above the sum of
%   the Highs, blocks must be destroyed by puts absorbed at the top (T).
%   Let X be the column at the top at the last absorbed put: it had to
%   rise to the top (T - P_X puts) and comes down to its interval
%   (T - High_X takes); after that moment the sum of positions is kept,
%   so the other columns stood at positions summing to at most their
%   Highs + High_X - T, and took at least their positions now minus
%   that.  The bound is the least over the candidates X.  Positions
%   summing below the Lows cannot rise: no plan.
%   within_budget(+Ctx, +Ids, +R): some way to make the target's
%   closeness from per-column outcomes has a bound of at most R.  The
%   ways are tried depth first over the columns, dropping a partial one
%   as soon as its needed takes or puts exceed R; the first way within
%   R ends the test.
within_budget(Ctx, Ids, R) :-
    Ctx = ctx(_, _, _, _, _, _, Top, F-D, ColumnOutcomes),
    outcome_way(ColumnOutcomes, Ids, F, D, R, f(0, 0, 0, 0, 0), Sums, Cs),
    sums_lower(Top, Sums, Cs, H),
    H =< R,
    !.

%   state_lower(+Ctx, +Ids, -H): the least bound over all the ways.
state_lower(Ctx, Ids, H) :-
    Ctx = ctx(_, _, _, _, _, _, Top, F-D, ColumnOutcomes),
    aggregate_all(min(H1),
                  ( outcome_way(ColumnOutcomes, Ids, F, D, inf,
                                f(0, 0, 0, 0, 0), Sums, Cs),
                    sums_lower(Top, Sums, Cs, H1)
                  ),
                  H),
    number(H).

outcome_way(Oss, Ids, F, D, R, Sums0, Sums, Cs) :-
    length(Oss, Left),
    outcome_way(Oss, Ids, Left, F, D, R, Sums0, Sums, Cs).

%   Left: the columns still to choose, each failing at most once, so a
%   partial way that leaves more failing columns than columns is dropped;
%   a way with no failing column left has no distance left.
outcome_way([], [], _, 0, 0, _, Sums, Sums, []).
outcome_way([Os|Oss], [Id|Ids], Left0, F0, D0, R, Sums0, Sums, [C|Cs]) :-
    Left is Left0 - 1,
    member(o(F1, D1, Term), Os),
    F is F0 - F1,
    F >= 0,
    F =< Left,
    D is D0 - D1,
    D >= 0,
    (   F =:= 0
    ->  D =:= 0
    ;   true
    ),
    arg(Id, Term, C),
    C = c(NT1, NP1, _, _, _, _, _),
    NT1 \== inf,
    NP1 \== inf,
    add_figure(C, Sums0, Sums1),
    Sums1 = f(NT, NP, _, _, _),
    NT =< R,
    NP =< R,
    outcome_way(Oss, Ids, Left, F, D, R, Sums1, Sums, Cs).

sums_lower(Top, f(NT, NP, S, SH, SL), Cs, H) :-
    S >= SL,
    E is S - SH,
    (   E =< 0
    ->  H is max(NT, NP)
    ;   foldl(absorber_lower(Top, NT, NP, S, SH, E), Cs, inf, H)
    ).

column_figure(Term, Id, C) :-
    arg(Id, Term, C).

add_figure(c(NT1, NP1, P1, H1, L1, _, _), f(NT0, NP0, S0, SH0, SL0),
           f(NT, NP, S, SH, SL)) :-
    NT is NT0 + NT1,
    NP is NP0 + NP1,
    S is S0 + P1,
    SH is SH0 + H1,
    SL is SL0 + L1.

absorber_lower(Top, NT, NP, S, SH, E, c(NTX, NPX, PX, HX, _, Up, Down),
               H0, H) :-
    (   ( Up == inf ; Down == inf )
    ->  H = H0
    ;   Others is max(NT - NTX, S - PX - (SH - HX) + Top - HX),
        Takes is Others + max(NTX, Down),
        Puts is NP - NPX + Up + E,
        H is min(H0, max(Takes, Puts))
    ).

prolog:message(error(qgolog(lexical_too_many_columns(N, Max)), _)) -->
    [ 'The search planner (lexical-first) plans at most ~w columns, not ~w: it tries every move between two columns at each step; use --planner optimal for more.'-[Max, N] ].
prolog:message(error(qgolog(lexical_scale_too_large(Top, Max)), _)) -->
    [ 'The search planner (lexical-first) plans on scales up to a top count of ~w, not ~w: its tables grow with the cube of the belief positions; use --planner optimal for this scale.'-[Max, Top] ].
prolog:message(error(qgolog(lexical_no_plan(Max)), _)) -->
    [ 'Internal error: the lexical planner found no plan of ~w moves, the optimal planner\'s length.'-[Max] ].
