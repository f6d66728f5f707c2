:- module(qgolog_blocks_optimal_types,
          [ types_plan/5,               % +Scale, +Observed, +Goal, -Plan, -Key
            types_plan_of_types/4,      % +Scale, +Types, -Plan, -Key
            types_lower_bound/4,        % +Scale, +Observed, +Goal, -Key
            runs_moves/4,               % +TakeRuns, +PutRuns, -Moves, ?Tail
            move_run/4,                 % +N, +Move, -Moves, ?Tail
            column_types/4,             % +Scale, +Observed, +Goal, -Types
            column_codes/4,             % +Scale, +Observed, +Goal, -Codes
            column_types_of_codes/3,    % +Scale, +Codes, -Types
            code_counts/3,              % +Codes, +NT, -CodeCounts
            words_interleave/2,         % +Words, +Moves
            words_moves/2,              % +Words, -Moves
            words_runs/5,               % +Words, -TakeRuns, ?TakeTail, -PutRuns, ?PutTail
            cost_key/3,                 % +Weights, +Cost, -Key
            key_cost/3                  % +Weights, +Key, -Cost
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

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
knapsack/6 (qgolog_blocks_optimal_knapsack) solves it exactly over the
types with their counts: the LP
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
the plan never destroys: qgolog_blocks_optimal_destroy covers those),
when a column needs a word of two turns or a lender's word with more
letters than its end needs, or when the words do not interleave.
qgolog_blocks_optimal then tries its other methods (the destroying
plans, words up to 64 columns, joint search up to 8); of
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
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/plan_bound), [belief_distances/5]).
:- use_module(library(qgolog/blocks/words), [johnson_makespan/2, take_chain/3, put_chain/3]).
:- use_module(library(qgolog/blocks/optimal_knapsack)).

%!  types_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!             -Plan:list, -Key) is semidet.
%
%   Plan is a shortest plan to a closest situation and Key =
%   k(Failing, Distance, Moves) its end; succeeds only when the plan
%   meets the lower bound of types_lower_bound/4 (so it is optimal),
%   fails otherwise.  The input is trusted (qgolog_blocks_optimal checks it).

types_plan(Scale, Observed, Goal, Plan, Key) :-
    column_types(Scale, Observed, Goal, Types),
    types_plan_of_types(Scale, Types, Plan, Key).

%!  types_plan_of_types(+Scale, +Types:list, -Plan:list, -Key) is semidet.
%
%   As types_plan/5, from the column types of column_types/4.

types_plan_of_types(Scale, Types, Plan, Key) :-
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

%!  column_types(+Scale, +Observed:list(atom), +Goal:list(atom),
%!               -Types:list) is det.
%
%   Types has one ty(Id, Count, Start, Indices, Ends) per column type
%   (observed quality and goal) in use, Id from 1: Count columns, at
%   Indices, start at position Start; Ends are the beliefs a column of
%   the type reaches, in standard order of belief, as e(EndId, F, D, Dl,
%   T, Word): closeness c(F, D), change of position Dl, fewest takes T,
%   and Word = w(Shape, T, P), a word of at most one turn that ends there
%   with T takes and the fewest puts P, none absorbed, or `none`.

column_types(Scale, Observed, Goal, Types) :-
    column_codes(Scale, Observed, Goal, Codes),
    column_types_of_codes(Scale, Codes, Types).

%!  column_codes(+Scale, +Observed:list(atom), +Goal:list(atom),
%!               -Codes:list(integer)) is det.
%
%   Codes has the type code (IQ - 1) * NQ + IG of each column (IQ, IG
%   the indices from 1 of its observed and goal qualities among the NQ
%   of Scale), so that grouping the columns sorts integers.

column_codes(Scale, Observed, Goal, Codes) :-
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    findall(Q-Row,
            ( nth1(IQ, Names, Q),
              findall(G-Code,
                      ( nth1(IG, Names, G),
                        Code is (IQ - 1) * NQ + IG ),
                      Row) ),
            CodeOf),
    column_codes_(Observed, Goal, CodeOf, Codes).

%   Two short look-ups per column: the row of the observed quality, then
%   the goal's code in it.
column_codes_([], [], _, []).
column_codes_([Q|Qs], [G|Gs], CodeOf, [Code|Codes]) :-
    memberchk(Q-Row, CodeOf),
    memberchk(G-Code, Row),
    column_codes_(Qs, Gs, CodeOf, Codes).

%!  column_types_of_codes(+Scale, +Codes:list(integer), -Types:list) is det.
%
%   As column_types/4, from the columns' codes of column_codes/4.

column_types_of_codes(Scale, Codes, Types) :-
    scale_quality_names(Scale, Names),
    length(Names, NQ),
    NameTerm =.. [names|Names],
    NT is NQ * NQ,
    code_counts(Codes, NT, CodeCounts),
    length(CodeCounts, NUsed),
    (   NUsed =< 12
    ->  maplist(code_group(Codes), CodeCounts, Groups0)
    ;   foldl(keyed_code, Codes, Keyed, 1, _),
        keysort(Keyed, Sorted),
        group_pairs_by_key(Sorted, Groups0)
    ),
    maplist(code_type(NQ, NameTerm), Groups0, Groups),
    foldl(type_data(Scale), Groups, Types, 1, _).

%!  code_counts(+Codes:list(integer), +NT:positive_integer,
%!              -CodeCounts:list(pair)) is det.
%
%   CodeCounts has Code-Count for every code of 1..NT that occurs in
%   Codes, in order of code: one pass with a local counter term.

code_counts(Codes, NT, CodeCounts) :-
    length(Zeros, NT),
    maplist(=(0), Zeros),
    Counter =.. [counts|Zeros],
    count_codes(Codes, Counter),
    findall(C-K, ( between(1, NT, C), arg(C, Counter, K), K > 0 ),
            CodeCounts).

count_codes([], _).
count_codes([C|Cs], Counter) :-
    arg(C, Counter, K0),
    K is K0 + 1,
    nb_setarg(C, Counter, K),
    count_codes(Cs, Counter).

%   The columns of one code, in order: one pass over the codes per code
%   in use (a few passes cost less than sorting a million pairs).
code_group(Codes, Code-_, Code-Is) :-
    code_indices(Codes, 1, Code, Is).

code_indices([], _, _, []).
code_indices([C|Cs], I, Code, Is) :-
    I1 is I + 1,
    (   C =:= Code
    ->  Is = [I|Is1],
        code_indices(Cs, I1, Code, Is1)
    ;   code_indices(Cs, I1, Code, Is)
    ).

keyed_code(Code, Code-I, I, I1) :-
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

%!  cost_key(+Weights, +Cost:integer, -Key) is det.
%!  key_cost(+Weights, +Key, -Cost:integer) is det.
%
%   A knapsack cost and the closeness-and-length key k(F, D, L) it
%   encodes, Cost = W1 * F + W2 * D + L for Weights = w(W1, W2).

cost_key(w(W1, W2), Cost, k(F, D, L)) :-
    F is Cost // W1,
    R is Cost mod W1,
    D is R // W2,
    L is R mod W2.

key_cost(w(W1, W2), k(F, D, L), Cost) :-
    Cost is W1 * F + W2 * D + L.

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

%!  words_interleave(+Words:list, +Moves:nonneg) is semidet.
%
%   The words w(Column, Shape, Takes, Puts) (Shape n, t, p, tp or pt)
%   interleave into a plan of Moves moves (qgolog_blocks_words: both
%   Johnson makespans at most Moves).

words_interleave(Words, L) :-
    interleave_ok(Words, L).

interleave_ok(Words, L) :-
    findall(A-B, member(w(_, tp, A, B), Words), TP),
    johnson_makespan(TP, JT),
    JT =< L,
    findall(B-A, member(w(_, pt, A, B), Words), PT),
    johnson_makespan(PT, JP),
    JP =< L.

%!  words_moves(+Words:list, -Moves:list) is det.
%
%   Moves interleaves the words w(Column, Shape, Takes, Puts): the take
%   sequence is tp-takes, t-takes, pt-takes, the put sequence pt-puts,
%   p-puts, tp-puts, tp and pt words in Johnson's order; both are lists
%   of runs Column-Count (one per word), zipped into moves.  A plan iff
%   words_interleave/2 holds.

words_moves(Words, Plan) :-
    words_runs(Words, Takes, [], Puts, []),
    runs_moves(Takes, Puts, Plan, []).

%!  words_runs(+Words:list, -TakeRuns:list, ?TakeTail:list,
%!             -PutRuns:list, ?PutTail:list) is det.
%
%   The take and put sequences of words_moves/2 as runs Column-Count
%   (difference lists), before they are zipped into moves.

words_runs(Words, Takes, TakesTail, Puts, PutsTail) :-
    partition(shape_is(tp), Words, TP0, Rest1),
    partition(shape_is(pt), Rest1, PT0, Rest2),
    partition(shape_is(t), Rest2, Ts, Ps),
    johnson_words(TP0, take_first, TP),
    johnson_words(PT0, put_first, PT),
    runs(TP, takes, Takes, Takes1),
    runs(Ts, takes, Takes1, Takes2),
    runs(PT, takes, Takes2, TakesTail),
    runs(PT, puts, Puts, Puts1),
    runs(Ps, puts, Puts1, Puts2),
    runs(TP, puts, Puts2, PutsTail).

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
    move_run(N, move(X, Y), Moves0, Moves1),
    NX1 is NX - N,
    NY1 is NY - N,
    rest_run(NX1, X, Xs, Xs1),
    rest_run(NY1, Y, Ys, Ys1),
    runs_moves(Xs1, Ys1, Moves1, Moves).

rest_run(0, _, Rs, Rs) :- !.
rest_run(N, I, Rs, [I-N|Rs]).

%!  move_run(+N:nonneg, +Move, -Moves:list, ?Tail:list) is det.
%
%   Moves is N times the term Move followed by Tail: one term for the
%   run, so a long plan takes a list cell per move, not a cell and a
%   term; eight cells a step, so that most of the work is the cells.

move_run(N, Move, Moves0, Moves) :-
    (   N >= 8
    ->  Moves0 = [Move, Move, Move, Move, Move, Move, Move, Move|Moves1],
        N1 is N - 8,
        move_run(N1, Move, Moves1, Moves)
    ;   N =:= 0
    ->  Moves0 = Moves
    ;   Moves0 = [Move|Moves1],
        N1 is N - 1,
        move_run(N1, Move, Moves1, Moves)
    ).
