:- module(qgolog_blocks_robust,
          [ robust_plan/5,                  % +Scale, +Observed, +Goal, +Options, -Result
            plan_success_probability/6,     % +Scale, +Observed, +Goal, +Plan, -P, -PColumns
            plan_success_probability/7,     % +Scale, +Observed, +Goal, +Plan, +Options, -P, -PColumns
            column_change_probability/5,    % +Scale, +Dist, +Goal, +Change, -P
            column_priors/4,                % +Scale, +Observed, +Options, -Dists
            plan_changes/3,                 % +Columns, +Plan, -Changes
            robust_plan_distributions/4,    % +Scale, +Dists, +Goal, -Result
            robust_plan_distributions/5,    % +Scale, +Dists, +Goal, +Options, -Result
            robust_success_probability/4,   % +Scale, +Dists, +Goal, -P
            success_table/4,                % +Scale, +Dists, +Goal, -Table
            success_table/5,                % +Scale, +Dists, +Goal, +Range, -Table
            tables_success_probability/3,   % +Table1, +Table2, -P
            tables_product/4                % +Table1, +Table2, +Range, -Table
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Robust plans: the exact chance that an open-loop plan succeeds

The robot saw each column as a quality; under the probability model
(qgolog_qbelief_probability) the true count of column i is a random N_i with a
prior over the observed interval (uniform, or given), the columns
independent.  An open-loop plan is a list of `move(From, To)`, columns
numbered from 1.  In the world a take from a truly empty column fails and
moves nothing.  The plan *succeeds* when no move fails and every column
ends in its goal quality's interval.

**Why the order of moves does not matter here.**  As long as no move fails,
column i's count after any prefix of the plan is N_i plus its puts minus
its takes so far, whatever the other columns hold.  So "no move fails and
column i ends in its goal" is an event about N_i alone, and

    P(success) = prod_i P(column i never takes at 0 and ends in goal).

For a column that only gives k blocks (net change d = -k) its takes all
succeed iff N_i >= k, which already follows from N_i - k lying in the goal
interval (counts are >= 0); a column that only receives never fails.  So
with net change d_i the column succeeds with probability

    f_i(d_i) = P(N_i + d_i in goal_i)

and a column that both gives and receives gains nothing (putting first
never lets more takes succeed than the net change allows).  robust_plan/5
therefore chooses net changes d_i with sum 0 (blocks are conserved)
maximising prod_i f_i(d_i), each column a pure giver, taker or untouched,
and any pairing of givers with takers is an optimal plan.  A plan given
from elsewhere (e.g. the paper model's) is scored by
plan_success_probability/6, which follows each column's count
distribution through the moves, dropping at each take the mass at 0 (the
runs in which that take fails).

**The optimisation** is a dynamic program over the columns (last to
first) whose state is the sum S of the changes chosen so far; for each
S it keeps the best value.  Only changes with f_i(d) > 0 are tried (a few
per column: d from goal-low minus support-high to goal-high minus
support-low), so the table stays small: O(columns * states * choices),
milliseconds for the paper's 5 columns.  Order of preference: largest
p_success, then fewest moves (sum of positive d_i), then the
lexicographically smallest list of changes.  When no choice of changes
gives p_success > 0 (e.g. one column that must grow and nothing to take
from), a second pass allows every change from -support-high to
top-support-low and maximises first the number of columns that may
succeed, then the product of their probabilities, then fewer moves; the
result then has p_success 0.

**Only the chance.**  An online robot valuing an observation or a probe
needs only p_success, for many beliefs that differ in one or two
columns.  success_table/5 runs the same dynamic program keeping, per sum
of a group of columns' changes, only the best product (no tie-breaking,
no plan); robust_success_probability/4 is its entry at 0 for all the
columns, and tables_success_probability/3 combines the tables of two
groups: the best product of all the columns is the best over S of the
first group's best at S times the second's at -S.

The plan pairs givers with takers in column order: the k-th block given
(givers in column order, each giving all its blocks in a row) goes to the
k-th block received.

Result is a dict

    _{plan: [move(From,To), ...], changes: [D1, ...], moves: M,
      p_success: P, p_column: [P1, ...], guaranteed: Bool}

with exact rationals, `guaranteed` true iff P =:= 1.

Options (robust_plan/5, plan_success_probability/7): `priors(List)`, one
entry per column, each `uniform` or a list `Count-Weight` (see
qgolog_qbelief_probability:prior_distribution/4).

    ?- paper_scale(S),
       robust_plan(S, [medium,small,zero,medium,large],
                      [large,zero,small,small,large], [], R).
    R = _{changes:[4,-1,1,-4,0], guaranteed:false, moves:5,
          p_column:[1,1r4,1,1,1], p_success:1r4,
          plan:[move(2,1),move(4,1),move(4,1),move(4,1),move(4,3)]}.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).           % lambdas compiled, not copied per call
:- use_module(library(pairs)).
:- use_module(library(option)).
:- use_module(library(assoc)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/interval), [quality_bounds/4]).
:- use_module(library(qgolog/qbelief/probability)).

:- multifile prolog:message//1.

%!  robust_plan(+Scale, +Observed:list(atom), +Goal:list(atom), +Options, -Result) is det.
%
%   Result (a dict, module documentation) holds a plan of greatest exact
%   probability of success.
%
%   @error qgolog(length_mismatch(Observed, Goal)) when the lists differ
%   in length; qgolog(unknown_quality(Q, Names)); qgolog(bad_prior(P, Why));
%   qgolog(bad_priors(Priors, N)) when priors(List) has not one entry per
%   column.

robust_plan(Scale, Observed, Goal, Options, Result) :-
    check_columns(Scale, Observed, Goal),
    must_be(list, Options),
    column_priors(Scale, Observed, Options, Dists),
    maplist(goal_bounds(Scale), Goal, GoalBounds),
    robust_plan_(Scale, 0, Dists, GoalBounds, Result).

%!  robust_plan_distributions(+Scale, +Dists:list, +Goal:list(atom), -Result) is det.
%
%   As robust_plan/5, but the belief about each column is given directly
%   as a count distribution (`Count-P` pairs, counts ascending, P > 0,
%   summing to 1), e.g. the belief of an online robot after moves and
%   observations.
%
%   @error qgolog(length_mismatch(Dists, Goal)); qgolog(unknown_quality(Q, Names));
%   qgolog(bad_distribution(Dist)) for a list that is not such a
%   distribution.

robust_plan_distributions(Scale, Dists, Goal, Result) :-
    robust_plan_distributions(Scale, Dists, Goal, [], Result).

%!  robust_plan_distributions(+Scale, +Dists:list, +Goal:list(atom), +Options, -Result) is det.
%
%   As robust_plan_distributions/4.  Option `saturation_penalty(W)` (a
%   number, default 0): plan as if a column ending above the top of the
%   scale cost W more, i.e. maximise the product of
%   max(0, P(N + d in goal) - W * P(N + d > top)); `p_success` and
%   `p_column` are then these penalised values.  An online robot uses it
%   to keep blocks off columns whose count its sensor could no longer
%   tell (a count above the top is seen as the top quality).

robust_plan_distributions(Scale, Dists, Goal, Options, Result) :-
    must_be(list, Options),
    option(saturation_penalty(W), Options, 0),
    must_be(number, W),
    checked_goal_bounds(Scale, Dists, Goal, GoalBounds),
    robust_plan_(Scale, W, Dists, GoalBounds, Result).

%   checked_goal_bounds(+Scale, +Dists, +Goal, -GoalBounds): the input
%   checked (distributions, one goal quality per column) and each goal
%   quality's interval of counts.
checked_goal_bounds(Scale, Dists, Goal, GoalBounds) :-
    must_be(list(list), Dists),
    must_be(list, Goal),
    maplist(check_distribution, Dists),
    length(Dists, N),
    length(Goal, M),
    (   N =:= M
    ->  true
    ;   throw(error(qgolog(length_mismatch(Dists, Goal)), _))
    ),
    maplist(goal_bounds(Scale), Goal, GoalBounds).

%!  robust_success_probability(+Scale, +Dists:list, +Goal:list(atom), -P) is det.
%
%   P is the `p_success` of robust_plan_distributions/4 (no penalty),
%   computed without the plan: the largest product of the columns'
%   probabilities over net changes summing to 0 (success_table/5), or
%   0 when no changes summing to 0 all have positive probability (the
%   full planner's second pass then leaves some column at 0).  For
%   callers that need only the chance, e.g. an online robot valuing an
%   observation or a probe.
%
%   @error as robust_plan_distributions/4.

robust_success_probability(Scale, Dists, Goal, P) :-
    success_table(Scale, Dists, Goal, 0-0, Table),
    (   memberchk(0-P0, Table)
    ->  P = P0
    ;   P = 0
    ).

%!  success_table(+Scale, +Dists:list, +Goal:list(atom), -Table:list) is det.
%
%   Table maps each net change S of a group of columns (`S-P` pairs, S
%   ascending) to the largest product P of their probabilities of ending
%   in their goals (column_change_probability/5) over net changes d_i,
%   each of positive probability, summing to S.  The success probability of all the
%   columns is the entry of S = 0; of two groups of columns,
%   tables_success_probability/3 of their tables.  An online robot that
%   changes one column's belief (an observation) keeps the table of the
%   others.  Dists and Goal as for robust_plan_distributions/4 ([] and []
%   give the table [0-1]).
%
%   @error as robust_plan_distributions/4.

success_table(Scale, Dists, Goal, Table) :-
    success_table(Scale, Dists, Goal, all, Table).

%!  success_table(+Scale, +Dists:list, +Goal:list(atom), +Range, -Table:list) is det.
%
%   As success_table/4, keeping only the sums S that a net change R in
%   Range (`Low-High`, integers) of the other columns can bring back to 0
%   (S + R = 0): a smaller table when the rest is known to change by
%   Low..High.  Range `all` keeps every sum (success_table/4).

success_table(Scale, Dists, Goal, Range, Table) :-
    checked_goal_bounds(Scale, Dists, Goal, GoalBounds),
    scale_top_count(Scale, Top),
    maplist(positive_choices(0, Top), Dists, GoalBounds, Choices),
    (   memberchk([], Choices)
    ->  Table = []
    ;   maplist(choice_bounds, Choices, Mins, Maxs),
        suffix_sums(Mins, MinRest),
        suffix_sums(Maxs, MaxRest),
        foldl(product_table(Range), Choices, MinRest, MaxRest, [0-1], Table)
    ).

%   suffix_sums([X1,...,Xn], [X2+...+Xn, ..., Xn, 0]): the sum of the
%   columns after each column.
suffix_sums([], []).
suffix_sums([_|Xs], [Rest|Sums]) :-
    suffix_sums(Xs, Sums),
    (   Xs = [X|_], Sums = [Rest1|_]
    ->  Rest is X + Rest1
    ;   Rest = 0
    ).

%!  tables_success_probability(+Table1:list, +Table2:list, -P) is det.
%
%   P is the success probability of two disjoint groups of columns with
%   success_table/4 tables Table1 and Table2: the largest T1(S) * T2(-S),
%   or 0 when no S is in both.  Equal to robust_success_probability/4 of
%   all the columns (a product of positive numbers is largest when each
%   group's part is).

tables_success_probability(Table1, Table2, P) :-
    findall(P12,
            ( member(S-P1, Table1),
              S2 is -S,
              memberchk(S2-P2, Table2),
              P12 is P1 * P2
            ),
            Ps),
    (   Ps == []
    ->  P = 0
    ;   max_list(Ps, P)
    ).

%!  tables_product(+Table1:list, +Table2:list, +Range, -Table:list) is det.
%
%   Table is the success table (success_table/5) of two disjoint groups
%   of columns together, from their tables (Range as for
%   success_table/5: the sums kept).

tables_product(Table1, Table2, Range, Table) :-
    findall(S-P,
            ( member(S1-P1, Table1),
              member(S2-P2, Table2),
              S is S1 + S2,
              kept_sum(Range, S, 0, 0),
              P is P1 * P2
            ),
            Pairs0),
    keysort(Pairs0, Pairs1),
    group_pairs_by_key(Pairs1, Groups),
    maplist([S-Ps, S-P]>>max_list(Ps, P), Groups, Table).

%   product_table(+Range, +Choices, +MinRest, +MaxRest, +Table0, -Table):
%   the table of one more column, keeping the sums S that the columns
%   after it (changes MinRest..MaxRest) and the rest (Range) can bring
%   back to 0.
product_table(Range, Choices, MinRest, MaxRest, Table0, Table) :-
    findall(S-P,
            ( member(S0-P0, Table0),
              member(c(D, F), Choices),
              S is S0 + D,
              kept_sum(Range, S, MinRest, MaxRest),
              P is P0 * F
            ),
            Pairs0),
    keysort(Pairs0, Pairs1),
    group_pairs_by_key(Pairs1, Groups),
    maplist([S-Ps, S-P]>>max_list(Ps, P), Groups, Table).

kept_sum(all, _, _, _).
kept_sum(Low-High, S, MinRest, MaxRest) :-
    S + MinRest + Low =< 0,
    S + MaxRest + High >= 0.

check_distribution(Dist) :-
    (   Dist = [_|_],
        maplist(distribution_entry, Dist),
        pairs_keys(Dist, Counts),
        sort(0, @<, Counts, Counts),
        pairs_values(Dist, Ps),
        sum_list(Ps, Sum),
        Sum =:= 1
    ->  true
    ;   throw(error(qgolog(bad_distribution(Dist)), _))
    ).

distribution_entry(N-P) :-
    integer(N),
    N >= 0,
    rational(P),
    P > 0.

robust_plan_(Scale, W, Dists, GoalBounds, Result) :-
    scale_top_count(Scale, Top),
    maplist(positive_choices(W, Top), Dists, GoalBounds, Choices1),
    (   best_changes(Choices1, Changes, PColumns)
    ->  true
    ;   scale_top_count(Scale, Top),
        maplist(all_choices(Top), Dists, GoalBounds, Choices2),
        best_changes(Choices2, Changes, PColumns)
    ),
    foldl([P, P0, P1]>>(P1 is P0 * P), PColumns, 1, PSuccess),
    changes_plan(Changes, Plan),
    length(Plan, Moves),
    (   PSuccess =:= 1
    ->  Guaranteed = true
    ;   Guaranteed = false
    ),
    Result = _{plan:Plan, changes:Changes, moves:Moves,
               p_success:PSuccess, p_column:PColumns,
               guaranteed:Guaranteed}.

check_columns(Scale, Observed, Goal) :-
    must_be(list, Observed),
    must_be(list, Goal),
    length(Observed, N),
    length(Goal, M),
    (   N =:= M
    ->  true
    ;   throw(error(qgolog(length_mismatch(Observed, Goal)), _))
    ),
    maplist(check_quality(Scale), Observed),
    maplist(check_quality(Scale), Goal).

check_quality(Scale, Q) :-
    quality_bounds(Scale, Q, _, _).

goal_bounds(Scale, Q, GL-GH) :-
    quality_bounds(Scale, Q, GL, GH).

%!  column_priors(+Scale, +Observed, +Options, -Dists) is det.
%
%   The prior distribution over counts of each column (`Count-P` lists):
%   uniform over the observed interval, or as given by `priors(List)`.

column_priors(Scale, Observed, Options, Dists) :-
    (   option(priors(Priors), Options)
    ->  length(Observed, N),
        (   is_list(Priors), length(Priors, N)
        ->  true
        ;   throw(error(qgolog(bad_priors(Priors, N)), _))
        ),
        maplist(column_prior(Scale), Observed, Priors, Dists)
    ;   maplist(uniform_prior(Scale), Observed, Dists)
    ).

uniform_prior(Scale, Q, Dist) :-
    column_prior(Scale, Q, uniform, Dist).

column_prior(Scale, Q, uniform, Dist) :-
    !,
    probability_initial(Scale, Q, [], pd(Dist, _)).
column_prior(Scale, Q, Prior, Dist) :-
    probability_initial(Scale, Q, [prior(Prior)], pd(Dist, _)).

%!  column_change_probability(+Scale, +Dist, +Goal, +Change:integer, -P) is det.
%
%   P is the probability that a column with count distribution Dist ends
%   in Goal's interval after net change Change with no take failing:
%   P(N + Change in goal).

column_change_probability(Scale, Dist, Goal, Change, P) :-
    must_be(integer, Change),
    quality_bounds(Scale, Goal, GL, GH),
    change_probability(Dist, GL-GH, Change, P).

change_probability(Dist, GL-GH, D, P) :-
    Low is GL - D,
    High is GH - D,
    distribution_mass_between(Dist, Low, High, P).

%   choice(D, F): net change D, column success probability F.

positive_choices(W, Top, Dist, GL-GH, Choices) :-
    support(Dist, Ls, Hs),
    DMin is GL - Hs,
    DMax is GH - Ls,
    findall(c(D, F),
            ( between(DMin, DMax, D),
              change_probability(Dist, GL-GH, D, F0),
              penalised(W, Top, Dist, D, F0, F),
              F > 0
            ),
            Choices).

penalised(W, Top, Dist, D, F0, F) :-
    (   W =:= 0
    ->  F = F0
    ;   Low is Top + 1 - D,
        distribution_mass_between(Dist, Low, inf, Above),
        F is max(0, F0 - W * Above)
    ).

all_choices(Top, Dist, GL-GH, Choices) :-
    support(Dist, Ls, Hs),
    DMin is -Hs,
    DMax is max(0, Top - Ls),
    findall(c(D, F),
            ( between(DMin, DMax, D),
              change_probability(Dist, GL-GH, D, F)
            ),
            Choices).

support(Dist, Low, High) :-
    Dist = [Low-_|_],
    last(Dist, High-_).

%   best_changes(+ChoicesPerColumn, -Changes, -PColumns) is semidet.
%
%   Values v(K, P, M): K columns with positive probability, P the product
%   of those probabilities, M moves.  Tables T_i map the sum S of the
%   changes of columns i..n to the best value of those columns.  Fails
%   when no choice of changes sums to 0.

best_changes(Choices, Changes, PColumns) :-
    maplist(choice_bounds, Choices, Mins, Maxs),
    prefix_sums(Mins, MinPrefix),
    prefix_sums(Maxs, MaxPrefix),
    reverse(Choices, RChoices),
    reverse(MinPrefix, RMinPrefix),
    reverse(MaxPrefix, RMaxPrefix),
    list_to_assoc([0-v(0, 1, 0)], Last),
    foldl(column_table, RChoices, RMinPrefix, RMaxPrefix, [Last], Tables),
    Tables = [First|_],
    get_assoc(0, First, Best),
    reconstruct(Choices, Tables, 0, Best, Changes, PColumns).

choice_bounds(Choices, Min, Max) :-
    Choices = [c(Min, _)|_],
    last(Choices, c(Max, _)).

%   prefix_sums([X1,...,Xn], [0, X1, X1+X2, ..., X1+...+X(n-1)]): the sum
%   of the columns before each column.
prefix_sums(Xs, Sums) :-
    foldl([X, S0-Acc0, S-[S0|Acc0]]>>(S is S0 + X), Xs, 0-[], _-RSums),
    reverse(RSums, Sums).

%   column_table(+Choices, +BeforeMin, +BeforeMax, +Tables0, -Tables):
%   the table of this column from the one after it; a sum S is kept
%   only if the columns before can bring it back to 0.
column_table(Choices, BeforeMin, BeforeMax, [Next|Tables0], [Table, Next|Tables0]) :-
    assoc_to_list(Next, NextPairs),
    findall(S-V,
            ( member(S1-V1, NextPairs),
              member(c(D, F), Choices),
              S is S1 + D,
              S >= -BeforeMax,
              S =< -BeforeMin,
              combine(D, F, V1, V)
            ),
            Pairs0),
    keysort(Pairs0, Pairs1),
    group_pairs_by_key(Pairs1, Groups),
    maplist([S-Vs, S-V]>>best_value(Vs, V), Groups, Pairs),
    list_to_assoc(Pairs, Table).

combine(D, F, v(K0, P0, M0), v(K, P, M)) :-
    M is M0 + max(0, D),
    (   F > 0
    ->  K is K0 + 1,
        P is P0 * F
    ;   K = K0,
        P = P0
    ).

best_value([V0|Vs], V) :-
    foldl([X, B0, B]>>( better(X, B0) -> B = X ; B = B0 ), Vs, V0, V).

better(v(K1, P1, M1), v(K2, P2, M2)) :-
    (   K1 =\= K2
    ->  K1 > K2
    ;   P1 =\= P2
    ->  P1 > P2
    ;   M1 < M2
    ).

same_value(v(K1, P1, M1), v(K2, P2, M2)) :-
    K1 =:= K2,
    P1 =:= P2,
    M1 =:= M2.

reconstruct([], [_], _, _, [], []).
reconstruct([Choices|Rest], [_, Next|Tables], S, V, [D|Ds], [F|Fs]) :-
    member(c(D, F), Choices),
    S1 is S - D,
    get_assoc(S1, Next, V1),
    combine(D, F, V1, V2),
    same_value(V2, V),
    !,
    reconstruct(Rest, [Next|Tables], S1, V1, Ds, Fs).

%   changes_plan(+Changes, -Plan): givers' blocks, in column order, to
%   takers' places, in column order.
changes_plan(Changes, Plan) :-
    foldl(column_tokens, Changes, 1-[]-[], _-RGive-RTake),
    reverse(RGive, Give),
    reverse(RTake, Take),
    maplist([F, T, move(F, T)]>>true, Give, Take, Plan).

column_tokens(D, I-G0-T0, I1-G-T) :-
    I1 is I + 1,
    K is abs(D),
    length(Ts, K),
    maplist(=(I), Ts),
    (   D < 0
    ->  append(Ts, G0, G),
        T = T0
    ;   append(Ts, T0, T),
        G = G0
    ).

%!  plan_changes(+Columns:nonneg, +Plan, -Changes) is det.
%
%   Changes is the net change of each of Columns columns under Plan,
%   counting every move as done.

plan_changes(Columns, Plan, Changes) :-
    must_be(nonneg, Columns),
    check_plan(Columns, Plan),
    numlist_(Columns, Is),
    maplist(column_net_change(Plan), Is, Changes).

column_net_change(Plan, I, D) :-
    aggregate_all(count, member(move(_, I), Plan), In),
    aggregate_all(count, member(move(I, _), Plan), Out),
    D is In - Out.

numlist_(0, []) :-
    !.
numlist_(N, Is) :-
    numlist(1, N, Is).

check_plan(Columns, Plan) :-
    must_be(list, Plan),
    maplist(check_move(Columns), Plan).

check_move(N, Move) :-
    (   Move = move(F, T),
        integer(F), integer(T),
        between(1, N, F), between(1, N, T),
        F =\= T
    ->  true
    ;   throw(error(qgolog(bad_move(Move, N)), _))
    ).

%!  plan_success_probability(+Scale, +Observed, +Goal, +Plan, -P, -PColumns) is det.
%!  plan_success_probability(+Scale, +Observed, +Goal, +Plan, +Options, -P, -PColumns) is det.
%
%   P is the exact probability that Plan, run open loop from columns seen
%   as Observed (priors as in robust_plan/5), has no failing move and ends
%   with every column in its Goal quality; PColumns the probability, per
%   column, that its own takes never find it empty and it ends in its
%   goal.  P is the product of PColumns (module documentation).
%
%   @error qgolog(bad_move(Move, Columns)) for a move that is not
%   `move(From, To)` with distinct columns 1..Columns.

plan_success_probability(Scale, Observed, Goal, Plan, P, PColumns) :-
    plan_success_probability(Scale, Observed, Goal, Plan, [], P, PColumns).

plan_success_probability(Scale, Observed, Goal, Plan, Options, P, PColumns) :-
    check_columns(Scale, Observed, Goal),
    must_be(list, Options),
    length(Observed, N),
    check_plan(N, Plan),
    column_priors(Scale, Observed, Options, Dists),
    maplist(goal_bounds(Scale), Goal, GoalBounds),
    numlist_(N, Is),
    maplist(column_plan_probability(Plan), Is, Dists, GoalBounds, PColumns),
    foldl([X, Q0, Q]>>(Q is Q0 * X), PColumns, 1, P).

column_plan_probability(Plan, I, Dist0, GL-GH, P) :-
    foldl(column_move(I), Plan, Dist0, Dist),
    distribution_mass_between(Dist, GL, GH, P).

column_move(I, move(F, T), Dist0, Dist) :-
    (   F =:= I
    ->  distribution_take_success(Dist0, Dist)
    ;   T =:= I
    ->  distribution_put(Dist0, Dist)
    ;   Dist = Dist0
    ).

prolog:message(error(qgolog(length_mismatch(Observed, Goal)), _)) -->
    { length(Observed, N), length(Goal, M) },
    [ 'The goal ~q has ~w columns but ~w columns were observed (~q).'-[Goal, M, N, Observed] ].
prolog:message(error(qgolog(bad_priors(Priors, N)), _)) -->
    [ 'Bad priors ~q: expected a list of ~w entries, each uniform or a list of Count-Weight pairs.'-[Priors, N] ].
prolog:message(error(qgolog(bad_distribution(Dist)), _)) -->
    [ 'Bad count distribution ~q: expected Count-P pairs, counts ascending, exact P > 0 summing to 1.'-[Dist] ].
prolog:message(error(qgolog(bad_move(Move, N)), _)) -->
    [ 'Bad move ~q: a move is move(From, To) with distinct columns between 1 and ~w.'-[Move, N] ].
