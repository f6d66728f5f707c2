:- module(qgolog_blocks_words,
          [ words_plan/5,               % +Scale, +Observed, +Goal, -Plan, -Key
            johnson_makespan/2,         % +Jobs, -Makespan
            take_chain/3,               % +Transitions, +Belief, -Beliefs
            put_chain/3                 % +Transitions, +Belief, -Beliefs
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Closest situations from per-column words (paper model)

A plan in the moving-blocks domain is, per column, a word over {t, p}
(takes and puts) that the column's own automaton accepts, and the words
must be *interleavable*: every move does one column's next t and another
column's next p.  qgolog_blocks_optimal handles the goals that monotone words
(and one absorbing column) reach; this module finds, for everything else,
the *closest* situation - most columns whose goal test holds, then the
smallest sum of distances between main belief and goal, then the fewest
moves - by choosing one word per column.

**Words.**  Each column may use a word with at most one turn: nothing,
t^a, p^b, t^a p^b (down, then up: a lender, or an overshoot that comes
back so that a 1/2 tie keeps the lower main belief) or p^b t^a (up,
then down: the absorbing column, or an overshoot from above).  A word
that reaches the top prototype may absorb any number of extra puts
there (at its end for t^a p^b and p^b, before the takes for p^b t^a).

**When words interleave.**  Let L be the number of takes (= puts).  In
some schedule all takes of t^a p^b words come first, then those of t^a
words, then those of p^b t^a words; all puts of p^b t^a words come
first, then those of p^b words, then those of t^a p^b words: moving a
letter of another kind out of the way never breaks a word's order.
Within the t^a p^b words this is a two-machine flow shop (takes on the
first machine, puts on the second) and the words fit iff its makespan,
by Johnson's rule, is at most L; the same holds for the p^b t^a words
with the machines swapped.  So a choice of words is a plan iff
takes = puts and both makespans are at most L; the plan is built by
pairing the two sequences above.

**Proof.**  qgolog_blocks_plan_bound gives a lower bound k(F, D, L) on the
closeness and length of every plan, one-turn or not.  The search below
looks only for a plan of one-turn words that *meets* it, so a plan it
returns is optimal among all plans.  When there is none, a second,
slower bound of that module (the coupled knapsack) is tried, and when
that is not met either (the bound is not tight, or an optimal plan
needs a word with two turns, as in [zero,small,medium,medium,zero] ->
[zero,zero,zero,small,zero], whose 15-move plan has t^3 p^2 t^2 in
column 2), words_plan/5 fails and qgolog_blocks_optimal falls back to exact
search.

**Search.**  Depth first over the columns, each column's options
sorted by cost, for a choice whose end has exactly the bound's
closeness and length.  A partial choice is dropped when no word may be
longer than the bound's L, when the remaining columns cannot bring the
closeness to exactly the bound's with a number of takes that makes L
(a table of the fewest and most takes per closeness), or when their
best closeness under the constraint that blocks are destroyed only by
a word that absorbs (a table over the sum of position changes) is
worse.  Every plan is replayed against the model before it is returned.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/plan_bound)).

%!  words_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!             -Plan:list, -Key) is semidet.
%
%   Plan is a shortest plan to a closest situation; Key is
%   k(Failing, Distance, Moves) of its end.  Succeeds only when a plan
%   of one-turn words meets the lower bound of qgolog_blocks_plan_bound, so
%   the plan is optimal; fails otherwise (the caller then searches).

words_plan(Scale, Observed, Goal, Plan, Key) :-
    maplist(observed_belief(Scale), Observed, Bs0),
    belief_table(Scale, Goal, Bs0, Table),
    table_lower_bound(Table, Goal, Bs0, Bound1, Relaxed),
    pairs_keys_values(Types, Goal, Bs0),
    sort(Types, Distinct),
    maplist(type_options(Table), Distinct, TypeOptions),
    list_to_assoc(TypeOptions, OptionsOf),
    maplist(type_options_lookup(OptionsOf), Types, OptLists),
    suffix_bounds(OptLists, Bounds),
    length(Bs0, N),
    numlist(1, N, Is),
    pairs_keys_values(Cols, Is, OptLists),
    Start = part(0, 0, 0, 0, 0, 0, no, []),
    (   once(meet(Bound1, Cols, Bounds, Start, Words0))
    ->  Bound = Bound1, Words = Words0
    ;   coupled_bound(Relaxed, Bound2),
        Bound2 @> Bound1,
        once(meet(Bound2, Cols, Bounds, Start, Words0))
    ->  Bound = Bound2, Words = Words0
    ),
    build_plan(Words, Plan),
    Key = Bound,
    replays_to(Table, Goal, Bs0, Plan, Key).

%   ---------------------------------------------------------------
%   Options of one column
%   ---------------------------------------------------------------

%   Columns of one type (goal and belief) have the same options.
type_options(Table, G-B0, (G-B0)-Options) :-
    column_options(Table, G, B0, Options).

type_options_lookup(OptionsOf, Type, Options) :-
    get_assoc(Type, OptionsOf, Options).

%   o(F, D, T, P, Abs, Shape): the word's end has closeness F-D, it has
%   T takes and P puts (before extra absorbed puts); Abs = yes when the
%   word can absorb extra puts at the top; Shape is n, t, p, tp or pt.
column_options(table(Trans, Close), G, B0, Options) :-
    findall(O, column_option(Trans, Close, G, B0, O), Os0),
    sort(Os0, Options).

column_option(Trans, Close, G, B0, o(F, D, T, P, Abs, Shape)) :-
    take_chain(Trans, B0, Down),
    put_chain(Trans, B0, Up),
    at_top(Up, B0, Top0),
    (   Shape = n, T = 0, P = 0, B = B0, Abs = Top0
    ;   Shape = t, nth1(T, Down, B), P = 0, Abs = Top0
    ;   Shape = p, nth1(P, Up, B), T = 0, last_abs(P, Up, Abs)
    ;   Shape = tp, nth1(T, Down, BT),
        put_chain(Trans, BT, UpT),
        nth1(P, UpT, B), last_abs(P, UpT, Abs)
    ;   Shape = pt, nth1(P, Up, BP),
        last_abs(P, Up, Abs),
        take_chain(Trans, BP, DownP),
        nth1(T, DownP, B)
    ),
    get_assoc(G-B, Close, c(F, D)).

%!  take_chain(+Transitions, +Belief, -Beliefs:list) is det.
%
%   Beliefs are the beliefs after 1, 2, ... takes from Belief while takes
%   are possible; Transitions is an assoc Belief-t(AfterTake, AfterPut)
%   (AfterTake `none` where no take is possible).
take_chain(Trans, B0, Bs) :-
    get_assoc(B0, Trans, t(B1, _)),
    (   B1 == none
    ->  Bs = []
    ;   Bs = [B1|Bs1],
        take_chain(Trans, B1, Bs1)
    ).

%!  put_chain(+Transitions, +Belief, -Beliefs:list) is det.
%
%   Beliefs are the beliefs after 1, 2, ... puts from Belief until the
%   top (no absorbed put).
put_chain(Trans, B0, Bs) :-
    get_assoc(B0, Trans, t(_, B1)),
    (   B1 == B0
    ->  Bs = []
    ;   Bs = [B1|Bs1],
        put_chain(Trans, B1, Bs1)
    ).

at_top([], _, yes) :- !.
at_top(_, _, no).

%   A put word ending on the last belief of its chain is at the top.
last_abs(P, Up, Abs) :-
    (   length(Up, P)
    ->  Abs = yes
    ;   Abs = no
    ).

%   ---------------------------------------------------------------
%   Bounds: best cost of the remaining columns per position change
%   ---------------------------------------------------------------

%   Bounds: one entry per column position i (and a last for none left),
%   bounds(Exact, Absorbing, Any): the best k(F, D, T) of columns i..
%   per sum of position changes: Exact for choices with no word that can
%   absorb, as Sum-Key pairs; Absorbing for choices with one, and Any for
%   all, as Sum-Key pairs sorted by Sum with a running minimum (the best
%   for a sum at most Sum).  Blocks can only be destroyed by a word that
%   absorbs, so without one the changes must sum to exactly zero.
suffix_bounds(OptLists, Bounds) :-
    reverse(OptLists, RevLists),
    foldl(add_suffix, RevLists, [[(0-no)-k(0, 0, 0)]], Stack),
    foldl(add_range, RevLists, [[(0-0)-(0-0)]], RangeStack),
    maplist(suffix_tables, Stack, RangeStack, Bounds).

add_suffix(Options, [Next|Rest], [Table, Next|Rest]) :-
    findall((Dl-A)-k(F, D, T), ( member(o(F, D, T, P, A, _), Options),
                                 Dl is P - T ), Own0),
    cheapest_per_key(Own0, Own),
    findall((S-A)-k(F, D, T),
            ( member((D1-A1)-k(F1, E1, T1), Own),
              member((D2-A2)-k(F2, E2, T2), Next),
              S is D1 + D2, F is F1 + F2, D is E1 + E2, T is T1 + T2,
              either(A1, A2, A)
            ),
            Pairs),
    cheapest_per_key(Pairs, Table0),
    absorbing_front(Table0, none, Table).

%   Entries of choices with a word that absorbs (Abs = yes) are only
%   ever read as the best key for a sum at most some bound
%   (bound_at_most/3), and adding the same column's entry keeps the
%   order of keys.  So an entry, absorbing or not, whose sum is larger
%   than or equal to an absorbing entry's and whose key is no better
%   never changes a bound: drop it, so that the next column's product
%   is smaller.  Table is sorted by Sum-Abs (at most one entry each).
absorbing_front(Table, Best0, Front) :-
    (   Table == []
    ->  Front = []
    ;   Table = [(S-_)-_|_],
        same_sum(Table, S, No, Yes, Rest),
        (   Yes = yes(KY), ( Best0 == none ; KY @< Best0 )
        ->  Best = KY
        ;   Best = Best0
        ),
        (   No = no(KN), ( Best == none ; \+ Best @=< KN )
        ->  Front = [(S-no)-KN|Front1]
        ;   Front = Front1
        ),
        (   Yes = yes(KY), Best == KY, Best \== Best0
        ->  Front1 = [(S-yes)-KY|Front2]
        ;   Front1 = Front2
        ),
        absorbing_front(Rest, Best, Front2)
    ).

same_sum([(S1-A)-K|Es], S, No, Yes, Rest) :-
    S1 == S,
    !,
    (   A == no
    ->  No = no(K),
        same_sum(Es, S, _, Yes, Rest)
    ;   Yes = yes(K),
        same_sum(Es, S, No, _, Rest)
    ).
same_sum(Es, _, none, none, Es).

either(no, no, no) :- !.
either(_, _, yes).

%   Ranges: per closeness F-D of columns i.., the fewest and the most
%   takes, as (F-D)-(MinT-MaxT).
add_range(Options, [Next|Rest], [Range, Next|Rest]) :-
    findall((F-D)-(T-T), member(o(F, D, T, _, _, _), Options), Own0),
    merge_ranges(Own0, Own),
    findall((F-D)-(Lo-Hi),
            ( member((F1-D1)-(Lo1-Hi1), Own),
              member((F2-D2)-(Lo2-Hi2), Next),
              F is F1 + F2, D is D1 + D2,
              Lo is Lo1 + Lo2, Hi is Hi1 + Hi2
            ),
            Pairs),
    merge_ranges(Pairs, Range).

merge_ranges(Pairs, Merged) :-
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Groups),
    maplist(merge_group, Groups, Merged).

merge_group(K-Ranges, K-(Lo-Hi)) :-
    pairs_keys_values(Ranges, Los, His),
    min_list(Los, Lo),
    max_list(His, Hi).

suffix_tables(Table, Range0, bounds(Exact, Absorbing, Any, Range)) :-
    list_to_assoc(Range0, Range),
    findall(S-K, member((S-no)-K, Table), Exact0),
    list_to_assoc(Exact0, Exact),
    findall(S-K, member((S-yes)-K, Table), Abs0),
    running_min(Abs0, Absorbing),
    findall(S-K, member((S-_)-K, Table), Any0),
    cheapest_per_key(Any0, Any1),
    running_min(Any1, Any).

%   The best key of the remaining columns when the chosen ones changed
%   positions by -Room in sum; Abs tells whether a chosen word absorbs.
remaining_bound(bounds(Exact, Absorbing, Any, _), Abs, Room, Best) :-
    (   Abs == yes
    ->  bound_at_most(Any, Room, Best)
    ;   findall(K, ( get_assoc(Room, Exact, K)
                   ; bound_at_most(Absorbing, Room, K)
                   ),
                Ks),
        min_member(Best, Ks)
    ).

running_min([], []).
running_min([S-K|Ps], [S-K|Ms]) :-
    running_min(Ps, K, Ms).

running_min([], _, []).
running_min([S-K|Ps], Min0, [S-Min|Ms]) :-
    (   K @< Min0
    ->  Min = K
    ;   Min = Min0
    ),
    running_min(Ps, Min, Ms).

%   The best key among sums at most Max; fails when there is none.
bound_at_most([S-K|Ps], Max, Best) :-
    S =< Max,
    bound_at_most_(Ps, Max, K, Best).

bound_at_most_([], _, K, K).
bound_at_most_([S-K|Ps], Max, K0, Best) :-
    (   S =< Max
    ->  bound_at_most_(Ps, Max, K, Best)
    ;   Best = K0
    ).

cheapest_per_key(Pairs, Cheapest) :-
    msort(Pairs, Sorted),
    first_per_key(Sorted, Cheapest).

first_per_key([], []).
first_per_key([K-V|Ps], [K-V|Cs]) :-
    drop_key(Ps, K, Rest),
    first_per_key(Rest, Cs).

drop_key([K1-_|Ps], K, Rest) :-
    K1 == K,
    !,
    drop_key(Ps, K, Rest).
drop_key(Ps, _, Ps).

%   ---------------------------------------------------------------
%   Search for a choice of words that meets the bound
%   ---------------------------------------------------------------

%   meet(+Target, +Cols, +Bounds, +Part, -Words) is nondet: a choice of
%   one option per column whose end has exactly the closeness and length
%   of Target = k(F, D, L), the lower bound.  Part is
%   part(F, D, T, P, Sum, MaxWord, Abs, ChosenRev) of the columns chosen.
meet(k(F, D, L), [], [_], part(F, D, L, P, _, _, _, Rev), Words) :-
    reverse(Rev, Chosen),
    leaf_words(Chosen, L, P, Words).
meet(Target, [I-Options|Cols], [_, Next|Bounds], Part0, Words) :-
    member(O, Options),
    extend(Part0, O, I, Part),
    promising(Target, Next, Part),
    meet(Target, Cols, [Next|Bounds], Part, Words).

%   The remaining columns can still make the end meet the target: no
%   word longer than L, the best closeness of the rest no worse, and the
%   rest can bring the closeness to exactly F-D with a number of takes
%   that makes L.
promising(k(Ft, Dt, Lt), Bounds, part(F, D, T, P, Sum, W, Abs, _)) :-
    W =< Lt,
    P =< Lt,
    Bounds = bounds(_, _, _, Range),
    RF is Ft - F,
    RD is Dt - D,
    get_assoc(RF-RD, Range, MinT-MaxT),
    T + MinT =< Lt,
    T + MaxT >= Lt,
    Room is -Sum,
    remaining_bound(Bounds, Abs, Room, k(F1, D1, T1)),
    FB is F + F1, DB is D + D1, TB is T + T1,
    k(FB, DB, TB) @=< k(Ft, Dt, Lt).

extend(part(F0, D0, T0, P0, S0, W0, A0, Rev), O, I,
       part(F, D, T, P, S, W, A, [I-O|Rev])) :-
    O = o(F1, D1, T1, P1, A1, _),
    either(A0, A1, A),
    F is F0 + F1, D is D0 + D1,
    T is T0 + T1, P is P0 + P1,
    S is S0 + P1 - T1,
    W is max(W0, T1 + P1).

%   leaf_words(+Chosen, +T, +P, -Words): the surplus of takes T - P is
%   absorbed at the top by one column; Words is a list of
%   w(Column, Shape, Takes, Puts) if the words interleave.
leaf_words(Chosen, T, P, Words) :-
    Surplus is T - P,
    Surplus >= 0,
    (   Surplus =:= 0
    ->  maplist(plain_word, Chosen, Words)
    ;   absorber_order(Chosen, Absorbers),
        member(A, Absorbers),
        maplist(absorbed_word(A, Surplus), Chosen, Words)
    ),
    interleave_ok(Words, T),
    !.

plain_word(I-o(_, _, T, P, _, Shape), w(I, Shape, T, P)).

%   Columns that can absorb, the ones whose words need no order first.
absorber_order(Chosen, Absorbers) :-
    findall(K-I, ( member(I-o(_, _, _, _, yes, Shape), Chosen),
                   absorb_rank(Shape, K) ),
            Pairs),
    keysort(Pairs, Sorted),
    pairs_values(Sorted, Absorbers).

absorb_rank(n, 0).
absorb_rank(p, 0).
absorb_rank(t, 1).
absorb_rank(tp, 1).
absorb_rank(pt, 1).

absorbed_word(A, X, I-o(_, _, T, P, _, Shape0), w(I, Shape, T, P1)) :-
    (   I =:= A
    ->  P1 is P + X,
        absorbed_shape(Shape0, Shape)
    ;   P1 = P, Shape = Shape0
    ).

absorbed_shape(n, p).
absorbed_shape(p, p).
absorbed_shape(t, pt).
absorbed_shape(tp, tp).
absorbed_shape(pt, pt).

interleave_ok(Words, L) :-
    findall(A-B, member(w(_, tp, A, B), Words), TP),
    johnson_makespan(TP, JT),
    JT =< L,
    findall(B-A, member(w(_, pt, A, B), Words), PT),
    johnson_makespan(PT, JP),
    JP =< L.

%!  johnson_makespan(+Jobs:list(pair), -Makespan:integer) is det.
%
%   The least makespan of the two-machine flow shop with jobs First-Second
%   (unit operations, Johnson's rule).

johnson_makespan(Jobs, Makespan) :-
    johnson_order(Jobs, Ordered),
    foldl(flow_step, Ordered, 0-0, _-Makespan).

johnson_order(Jobs, Ordered) :-
    partition(first_shorter, Jobs, Early0, Late0),
    msort(Early0, Early),
    map_list_to_pairs(second_of, Late0, Keyed),
    keysort(Keyed, Asc),
    reverse(Asc, Desc),
    pairs_values(Desc, Late),
    append(Early, Late, Ordered).

first_shorter(A-B) :-
    A < B.

second_of(_-B, B).

%   Completion times on the first and the second machine.
flow_step(A-B, C1-C2, E1-E2) :-
    E1 is C1 + A,
    E2 is max(E1, C2) + B.

%   ---------------------------------------------------------------
%   The plan: two sequences paired, as in the module comment
%   ---------------------------------------------------------------

build_plan(Words, Plan) :-
    include(shape_is(tp), Words, TPs0),
    include(shape_is(pt), Words, PTs0),
    johnson_words(TPs0, take_first, TPs),
    johnson_words(PTs0, put_first, PTs),
    letters(TPs, takes, TakesTP),
    letters(TPs, puts, PutsTP),
    letters(PTs, takes, TakesPT),
    letters(PTs, puts, PutsPT),
    include(shape_is(t), Words, Ts),
    letters(Ts, takes, TakesT),
    include(plain_put, Words, Ps),
    letters(Ps, puts, PutsP),
    append([TakesTP, TakesT, TakesPT], Takes),
    append([PutsPT, PutsP, PutsTP], Puts),
    maplist(make_move, Takes, Puts, Plan).

shape_is(S, w(_, S, _, _)).

plain_put(w(_, S, _, _)) :-
    memberchk(S, [n, p]).

%   Words in Johnson's order of their flow-shop jobs.
johnson_words(Words, Kind, Ordered) :-
    map_list_to_pairs(word_job(Kind), Words, Keyed),
    pairs_keys(Keyed, Jobs),
    johnson_order(Jobs, OrderedJobs),
    order_words(OrderedJobs, Keyed, Ordered).

word_job(take_first, w(_, _, T, P), T-P).
word_job(put_first, w(_, _, T, P), P-T).

order_words([], _, []).
order_words([J|Js], Keyed, [W|Ws]) :-
    selectchk(J-W, Keyed, Rest),
    order_words(Js, Rest, Ws).

letters(Words, Kind, Letters) :-
    foldl(word_letters(Kind), Words, Letters, []).

word_letters(Kind, w(I, _, T, P), L0, L) :-
    (   Kind == takes
    ->  N = T
    ;   N = P
    ),
    length(Is, N),
    maplist(=(I), Is),
    append(Is, L, L0).

make_move(X, Y, move(X, Y)).

%   ---------------------------------------------------------------
%   Check: the plan replays and ends with the promised closeness
%   ---------------------------------------------------------------

replays_to(Table, Goal, Bs0, Plan, Key) :-
    length(Plan, L),
    foldl(table_move(Table), Plan, Bs0, Bs),
    table_closeness(Table, Goal, Bs, L, Key).
