:- module(qgolog_qbelief_graded_sensing,
          [ graded_sensing_items/3      % +Quantities, +GradedItems, -Items
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Sensing declarations of graded domains, and the world's facts

A graded domain (docs/GRADED.md) may declare which actions sense which
graded quantity:

    graded_senses(look(O), distance(O)).                 % exact sensor
    graded_senses(read_level(T), level(T), noise(1r10)). % border noise E
    graded_senses(look(O), distance(O)) :- object(O).    % a rule is fine

The sensing result is a quality of the quantity's scale.  For every
declaration this module generates, for every model,

    prim_fluent(seen(H)), initially(seen(H), unknown)    once per quantity
    senses(A, seen(H))                                    the quality seen

and senses/5 clauses for the model's belief fluents, applied through the
engine's own sensing (IndiGolog's senses/5, after the action's causal
laws, by qgolog_golog_progress:state_sensed/5), with no causal law and
no extra action:

  - paper: sensing Q resets the belief in H to Q's prototype (the
    paper's observation):

        senses(A, Q, degree(H, Qk), D, true)       D = 1 if Qk = Q, else 0
        senses(A, Q, belief(H), Q, true)
        senses(A, Q, belief_position(H), P, true)  P = G*j, Q the j-th quality

  - interval, probability: the belief is conditioned on seeing Q with
    the declared noise E, exactly as qgolog_qbelief_model:model_observe/6
    does (interval: the possible counts intersected with those that can
    be seen as Q; probability: Bayesian conditioning), one senses/5
    clause per belief fluent, whose condition computes the new value
    from the fluents (qgolog_qbelief_graded_interval:interval_sensing_clauses/7,
    qgolog_qbelief_graded_probability:probability_sensing_clauses/7).
    An outcome that no possible count can give raises
    qgolog(graded_inconsistent_observation(H, Q, Counts)), as
    model_observe/6 raises qgolog(inconsistent_observation(Q, B)).

A result that is no quality of the scale changes only seen(H).

For the simulated world of any graded domain (qgolog_qbelief_graded_sim)
it also writes what the world needs to know, as static facts of the
domain:

    qgolog_graded_sim_quantity(H, Id)       every quantity instance
    qgolog_graded_sim_scale(Id, G, Qualities)   its scale, [q(Name, Low, High), ...];
                                            G the paper model's granularity, or
                                            the exact model: interval, probability
    qgolog_graded_sim_effect(A, H, K, Cond) every graded_effect/3,4
    qgolog_graded_sim_sensor(A, H, E)       every graded_senses/2,3 (E = 0 without noise)

Errors (thrown as qgolog(at(Src, What)), so the loader names file and
line): an undeclared quantity, a bad noise term, a third argument that is
not noise(E), an action that is not a compound or atom, one action
declared to sense two quantities.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/graded_interval), [interval_sensing_clauses/7]).
:- use_module(library(qgolog/qbelief/graded_probability), [probability_sensing_clauses/7]).

:- multifile prolog:message//1.

%!  graded_sensing_items(+Quantities:list, +GradedItems:list, -Items:list) is det.
%
%   Quantities are the quantity declarations of qgolog_qbelief_graded
%   (`q(Id, Head, Body, Scale, Model, Src)`, Model `paper(G)`,
%   `interval` or `probability(C)`), GradedItems the graded
%   declarations of the file (`item(Term, Src)`); Items the clauses
%   generated for its graded_senses/2,3 declarations and the world's
%   facts (module documentation).
%
%   @error qgolog(at(Src, What)) for a bad graded_senses declaration.

graded_sensing_items(Qs, Graded, Items) :-
    must_be(list, Qs),
    must_be(list, Graded),
    include(senses_item, Graded, SenseItems),
    maplist(sensor(Qs), SenseItems, Sensors),
    one_quantity_per_action(Sensors),
    maplist(sensor_clauses, Sensors, SensorItems0),
    append(SensorItems0, SensorItems),
    findall(Id, member(s(_, _, _, _, q(Id, _, _, _, _, _), _), Sensors), Ids0),
    sort(Ids0, Ids),
    seen_fluents(Qs, Ids, SeenItems),
    world_quantities(Qs, QuantityItems),
    include(effect_item, Graded, EffectItems),
    maplist(world_effect, EffectItems, WorldEffects),
    append([SeenItems, SensorItems, QuantityItems, WorldEffects], Items).

senses_item(item(T, _)) :-
    head_body(T, H, _),
    (   H = graded_senses(_, _)
    ;   H = graded_senses(_, _, _)
    ).

effect_item(item(T, _)) :-
    head_body(T, H, _),
    (   H = graded_effect(_, _, _)
    ;   H = graded_effect(_, _, _, _)
    ).

head_body(T, H, B) :-
    (   T = (H0 :- B0)
    ->  H = H0,
        B = B0
    ;   H = T,
        B = true
    ).

%   sensor(+Qs, +Item, -s(Action, Quantity, E, Body, QDecl, Src)): one
%   checked sensing declaration; QDecl is the quantity declaration with
%   its head unified with Quantity.

sensor(Qs, item(T, Src), s(A, H, E, B, Q, Src)) :-
    head_body(T, Head, B),
    (   Head = graded_senses(A, H)
    ->  E = 0
    ;   Head = graded_senses(A, H, Noise),
        sensor_noise(Noise, Src, E)
    ),
    (   callable(A)
    ->  true
    ;   at(Src, graded_bad_sensing_action(A))
    ),
    quantity_decl(Qs, H, Src, Q).

%   A sensing action returns one quality: two declarations whose actions
%   may be the same action must sense the same quantity.

one_quantity_per_action(Sensors) :-
    forall(( append(_, [s(A1, H1, _, _, _, _)|Rest], Sensors),
             member(s(A2, H2, _, _, _, Src), Rest),
             \+ A1 \= A2
           ),
           (   \+ \+ ( A1 = A2, H1 == H2 )
           ->  true
           ;   copy_term(A1-H1, A2-H),
               at(Src, graded_two_sensed(A2, H, H2))
           )).

sensor_noise(Noise, Src, E) :-
    (   nonvar(Noise),
        Noise = noise(E0),
        catch(noise_value(E0, E1), error(qgolog(bad_noise(_)), _), fail)
    ->  E = E1
    ;   at(Src, graded_bad_sensing_noise(Noise))
    ).

%   The declaration H belongs to (a fresh copy, its head unified with H).

quantity_decl(Qs, H, Src, Q) :-
    (   nonvar(H),
        member(Q0, Qs),
        Q0 = q(_, H0, _, _, _, _),
        \+ H \= H0
    ->  copy_term(Q0, Q),
        Q = q(_, H, _, _, _, _)
    ;   at(Src, graded_undeclared(H))
    ).

sensor_clauses(s(A, H, E, B, q(Id, H, QB, Scale, Model, _), Src), Items) :-
    Body = (B, QB),
    Common = [ (senses(A, seen(H)) :- Body),
               (qgolog_graded_sim_sensor(A, H, E) :- Body)
             ],
    model_sensing_clauses(Model, Id, Scale, A, H, E, Body, Sensed),
    append(Common, Sensed, Clauses),
    maplist(at_src(Src), Clauses, Items).

model_sensing_clauses(paper(G), Id, Scale, A, H, _, Body, Clauses) :-
    paper_sensing_clauses(G, Id, Scale, A, H, Body, Clauses).
model_sensing_clauses(interval, Id, Scale, A, H, E, Body, Clauses) :-
    interval_sensing_clauses(Id, Scale, A, H, E, Body, Clauses).
model_sensing_clauses(probability(_), Id, Scale, A, H, E, Body, Clauses) :-
    probability_sensing_clauses(Id, Scale, A, H, E, Body, Clauses).

%   The paper's observation: the belief reset to the prototype of the
%   quality seen.

paper_sensing_clauses(G, Id, Scale, A, H, Body, Clauses) :-
    get_dict(qualities, Scale, Qualities),
    Sensed = [ (senses(A, Q, belief(H), Q, true) :-
                    Body,
                    qgolog_graded_sim_scale(Id, _, Qs),
                    memberchk(q(Q, _, _), Qs)),
               (senses(A, Q, belief_position(H), P, true) :-
                    Body,
                    qgolog_graded_sim_scale(Id, G, Qs),
                    nth0(J, Qs, q(Q, _, _)),
                    P is G*J)
             ],
    findall((senses(A, Q, degree(H, Qk), D, true) :-
                 Body,
                 qgolog_graded_sim_scale(Id, _, Qs),
                 memberchk(q(Q, _, _), Qs),
                 (   Q == Qk
                 ->  D = 1
                 ;   D = 0
                 )),
            member(q(Qk, _, _), Qualities),
            Degrees),
    append(Sensed, Degrees, Clauses).

at_src(Src, C, item(C, Src)).

%   seen(H) for every quantity family that some action senses.

seen_fluents(Qs, Ids, Items) :-
    findall(Item,
            ( member(Id, Ids),
              memberchk(q(Id, H, B, _, _, Src), Qs),
              (   Item = item((prim_fluent(seen(H)) :- B), Src)
              ;   Item = item((initially(seen(H), unknown) :- B), Src)
              )
            ),
            Items0),
    copy_term(Items0, Items).

world_quantities(Qs, Items) :-
    findall(Item,
            ( member(q(Id, H, B, Scale, Model, Src), Qs),
              get_dict(qualities, Scale, Qualities),
              model_granularity(Model, G),
              (   Item = item((qgolog_graded_sim_quantity(H, Id) :- B), Src)
              ;   Item = item(qgolog_graded_sim_scale(Id, G, Qualities), Src)
              )
            ),
            Items0),
    copy_term(Items0, Items).

world_effect(item(T, Src), item(qgolog_graded_sim_effect(A, H, K, Cond), Src)) :-
    head_body(T, Head, _),
    (   Head = graded_effect(A, H, K0)
    ->  Cond = true
    ;   Head = graded_effect(A, H, K0, Cond)
    ),
    (   K0 = +(K1)
    ->  K = K1
    ;   K = K0
    ).

%   The world's scale fact carries the paper model's granularity, or the
%   name of the exact model (qgolog_qbelief_graded_sim builds the truth
%   state of the model from it).
model_granularity(paper(G), G).
model_granularity(interval, interval).
model_granularity(probability(_), probability).

at(Src, What) :-
    throw(error(qgolog(at(Src, What)), _)).

prolog:message(error(qgolog(graded_inconsistent_observation(H, Q, Counts)), _)) -->
    [ 'Seeing ~p as ~w is impossible under the belief (counts ~w): the sensor or the world contradicts the belief model.'-[H, Q, Counts] ].
prolog:message(error(qgolog(graded_bad_sensing_noise(N)), _)) -->
    [ 'the sensor noise ~p of a graded_senses declaration must be noise(E) with E a number at least 0 and below 0.5.'-[N] ].
prolog:message(error(qgolog(graded_two_sensed(A, H1, H2)), _)) -->
    [ '~p would sense both ~p and ~p; a sensing action returns one quality, so declare one graded_senses per action.'-[A, H1, H2] ].
prolog:message(error(qgolog(graded_bad_sensing_action(A)), _)) -->
    [ 'the sensing action ~p of a graded_senses declaration must be an action term such as look(O).'-[A] ].
