:- module(qgolog_qbelief_scale,
          [ paper_scale/1,              % -Scale
            scale_from_file/2,          % +File, -Scale
            scale_from_json/2,          % +Dict, -Scale
            scale_quality_names/2,      % +Scale, -Names
            scale_quality_index/3,      % +Scale, ?Quality, ?Index
            scale_quality_interval/4,   % +Scale, ?Quality, -Low, -High
            scale_top_count/2,          % +Scale, -Max
            scale_top_index/2,          % +Scale, -TopIndex
            count_quality/3,            % +Scale, +Count, -Quality
            parse_quality/3,            % +Scale, +Text, -Quality
            scale_granularity/2,        % +Scale, -G
            width_scale/3,              % +Width, +Names, -Scale
            dicts_as_json/2             % +Term0, -Term
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Scales of qualities

A scale orders qualities, each naming an interval of counts:

    scale{name:paper, qualities:[q(zero,0,0), q(small,1,4),
                                 q(medium,5,8), q(large,9,12)]}

The intervals are contiguous, start at 0 and increase.  Any such scale works
for the exact belief models; the paper's triangular model needs a zero
quality `{0}` followed by intervals of one equal width, its granularity
(scale_granularity/2).

A scale file is JSON:

    {"name": "width3",
     "qualities": [{"name": "zero",   "min": 0, "max": 0},
                   {"name": "small",  "min": 1, "max": 3}, ...]}

Quality names are lower-case words; on the command line a quality may be
given by its full name or its first letter, in any case.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/json_text)).

:- multifile prolog:message//1.

%!  paper_scale(-Scale) is det.
%
%   The scale of the paper: zero 0, small 1-4, medium 5-8, large 9-12.

paper_scale(scale{name:paper,
                  qualities:[q(zero,0,0), q(small,1,4),
                             q(medium,5,8), q(large,9,12)]}).

%!  width_scale(+Width:positive_integer, +Names:list(atom), -Scale) is det.
%
%   The scale with a zero quality {0} (the first of Names) and then one
%   interval of Width counts for each further name.

width_scale(Width, Names, Scale) :-
    must_be(positive_integer, Width),
    must_be(list(atom), Names),
    Names = [Zero|Rest],
    foldl(width_quality(Width), Rest, Qs, 1, _),
    format(atom(Name), 'width~w', [Width]),
    Scale0 = scale{name:Name, qualities:[q(Zero,0,0)|Qs]},
    check_scale(Scale0, Scale).

width_quality(Width, Name, q(Name, Low, High), Low, Next) :-
    High is Low + Width - 1,
    Next is High + 1.

%!  scale_from_file(+File, -Scale) is det.
%
%   Read a scale from a JSON file.
%
%   @error qgolog(bad_scale(File, Why)) if the file is no valid scale.

scale_from_file(File, Scale) :-
    must_be(atomic, File),
    (   data_file_problem(File, Problem)
    ->  throw(error(qgolog(bad_scale(File, Problem)), _))
    ;   true
    ),
    (   utf8_file_text(File, Text)
    ->  true
    ;   throw(error(qgolog(bad_scale(File, not_utf8)), _))
    ),
    json_text_dict(Text, Dict, Why),
    (   Why == ok
    ->  true
    ;   throw(error(qgolog(bad_scale(File, Why)), _))
    ),
    catch(scale_from_json(Dict, Scale),
          error(qgolog(bad_scale(_, Bad)), _),
          throw(error(qgolog(bad_scale(File, Bad)), _))).

%!  scale_from_json(+Dict, -Scale) is det.
%
%   Turn a JSON object (as read by json_read_dict/3) into a checked scale.
%
%   @error qgolog(bad_scale(json, Why)) naming what is wrong.

scale_from_json(Dict, Scale) :-
    (   is_dict(Dict), get_dict(qualities, Dict, Qs0), is_list(Qs0)
    ->  true
    ;   bad_scale(missing_qualities)
    ),
    (   get_dict(name, Dict, Name0)
    ->  atomic_name(Name0, Name)
    ;   Name = custom
    ),
    maplist(json_quality, Qs0, Qs),
    check_scale(scale{name:Name, qualities:Qs}, Scale).

json_quality(D, q(Name, Low, High)) :-
    (   is_dict(D),
        get_dict(name, D, Name0),
        get_dict(min, D, Low),
        get_dict(max, D, High)
    ->  atomic_name(Name0, Name)
    ;   bad_scale(bad_quality_entry(D))
    ).

atomic_name(Name0, Name) :-
    (   atomic(Name0), \+ number(Name0)
    ->  atom_string(Name1, Name0),
        downcase_atom(Name1, Name)
    ;   bad_scale(bad_name(Name0))
    ).

check_scale(Scale, Scale) :-
    Qs = Scale.qualities,
    (   Qs = [_,_|_]
    ->  true
    ;   bad_scale(too_few_qualities)
    ),
    maplist(check_quality_name, Qs),
    findall(N, member(q(N,_,_), Qs), Names),
    (   sort(Names, Sorted), length(Sorted, L), length(Names, L)
    ->  true
    ;   bad_scale(duplicate_names(Names))
    ),
    check_intervals(Qs, 0),
    last(Qs, q(_, _, Top)),
    scale_count_limit(Limit),
    (   Top =< Limit
    ->  true
    ;   bad_scale(too_large(Top, Limit))
    ).

%!  scale_count_limit(-Limit:integer) is det.
%
%   The largest top count a scale may have.  Belief tables and figures
%   have one entry per count, the exact models one per possible count,
%   and plans grow with the width of the qualities; a scale of
%   1,000,000,000 counts would exhaust memory or run for hours, so it is
%   refused when it is read, with this limit in the message.

scale_count_limit(10_000).

check_quality_name(q(Name, _, _)) :-
    (   atom(Name), atom_codes(Name, [C|Cs]), code_type(C, lower),
        forall(member(X, Cs), code_type(X, csym))
    ->  true
    ;   bad_scale(bad_name(Name))
    ).

check_intervals([], _).
check_intervals([q(Name, Low, High)|Qs], Expected) :-
    (   integer(Low), integer(High)
    ->  true
    ;   bad_scale(not_integer(Name))
    ),
    (   Low =:= Expected
    ->  true
    ;   bad_scale(gap(Name, Expected, Low))
    ),
    (   High >= Low
    ->  true
    ;   bad_scale(empty_interval(Name, Low, High))
    ),
    Next is High + 1,
    check_intervals(Qs, Next).

bad_scale(Why) :-
    throw(error(qgolog(bad_scale(json, Why)), _)).

%!  scale_quality_names(+Scale, -Names:list(atom)) is det.

scale_quality_names(Scale, Names) :-
    findall(N, member(q(N,_,_), Scale.qualities), Names).

%!  scale_quality_index(+Scale, ?Quality, ?Index) is semidet.
%
%   Index is the 0-based position of Quality on Scale.

scale_quality_index(Scale, Quality, Index) :-
    (   nonvar(Quality)
    ->  once(nth0(Index, Scale.qualities, q(Quality,_,_)))
    ;   nth0(Index, Scale.qualities, q(Quality,_,_))
    ).

%!  scale_quality_interval(+Scale, ?Quality, -Low, -High) is semidet.

scale_quality_interval(Scale, Quality, Low, High) :-
    (   nonvar(Quality)
    ->  memberchk(q(Quality, Low, High), Scale.qualities)
    ;   member(q(Quality, Low, High), Scale.qualities)
    ).

%!  scale_top_count(+Scale, -Max:integer) is det.
%
%   The largest count the scale names.

scale_top_count(Scale, Max) :-
    last(Scale.qualities, q(_, _, Max)).

%!  scale_top_index(+Scale, -Index:integer) is det.

scale_top_index(Scale, Index) :-
    length(Scale.qualities, N),
    Index is N - 1.

%!  count_quality(+Scale, +Count:nonneg, -Quality) is det.
%
%   Quality is the quality whose interval holds Count.
%
%   @error qgolog(count_out_of_scale(Count, Max)) above the top.

count_quality(Scale, Count, Quality) :-
    must_be(nonneg, Count),
    (   member(q(Q, Low, High), Scale.qualities),
        Count >= Low, Count =< High
    ->  Quality = Q
    ;   scale_top_count(Scale, Max),
        throw(error(qgolog(count_out_of_scale(Count, Max)), _))
    ).

%!  parse_quality(+Scale, +Text, -Quality) is det.
%
%   Text (atom or string) is a quality's full name or, when that is
%   unambiguous on Scale, its first letter, in any case.
%
%   @error qgolog(unknown_quality(Text, Names)) otherwise.

parse_quality(Scale, Text, Quality) :-
    must_be(atomic, Text),
    atom_string(A0, Text),
    downcase_atom(A0, A),
    scale_quality_names(Scale, Names),
    (   memberchk(A, Names)
    ->  Quality = A
    ;   atom_length(A, 1),
        include(initial_letter(A), Names, [Q])
    ->  Quality = Q
    ;   throw(error(qgolog(unknown_quality(Text, Names)), _))
    ).

initial_letter(Letter, Name) :-
    sub_atom(Name, 0, 1, _, Letter).

%!  scale_granularity(+Scale, -G:positive_integer) is det.
%
%   The common width of the non-zero qualities of a scale fit for the
%   paper's model (a zero quality {0}, then equal widths).
%
%   @error qgolog(not_paper_scale(Name, Why)) for other scales.

scale_granularity(Scale, G) :-
    Scale.qualities = [q(_, Low0, High0), q(_, Low1, High1)|Rest],
    (   Low0 =:= 0, High0 =:= 0
    ->  true
    ;   throw(error(qgolog(not_paper_scale(Scale.name, no_zero)), _))
    ),
    G is High1 - Low1 + 1,
    (   forall(member(q(_, L, H), Rest), H - L + 1 =:= G)
    ->  true
    ;   throw(error(qgolog(not_paper_scale(Scale.name, unequal)), _))
    ).

prolog:message(error(qgolog(bad_scale(Where, Why0)), _)) -->
    { dicts_as_json(Why0, Why) },
    [ 'Bad scale ~w: '-[Where] ],
    scale_why(Why).
prolog:message(error(qgolog(count_out_of_scale(Count, Max)), _)) -->
    [ 'Count ~w is above the top of the scale (~w).'-[Count, Max] ].
prolog:message(error(qgolog(unknown_quality(Text, Names)), _)) -->
    { atomic_list_concat(Names, ', ', List) },
    [ 'Unknown quality "~w" (the scale has: ~w).'-[Text, List] ].
prolog:message(error(qgolog(not_paper_scale(Name, Why)), _)) -->
    [ 'Scale ~w does not fit the paper model: '-[Name] ],
    paper_why(Why).

%!  dicts_as_json(+Term0, -Term) is det.
%
%   Term0 with every dict replaced by its JSON text, so that values read
%   from JSON print as JSON in messages: {"a":1}, not the dict _123{a:1}.

dicts_as_json(T0, T) :-
    (   is_dict(T0)
    ->  with_output_to(string(S), json_write_dict(current_output, T0, [width(0)])),
        atom_string(T, S)
    ;   compound(T0)
    ->  T0 =.. [F|As0],
        maplist(dicts_as_json, As0, As),
        T =.. [F|As]
    ;   T = T0
    ).

scale_why(no_file) --> [ 'no such file.' ].
scale_why(directory) --> [ 'it is a directory, not a file.' ].
scale_why(not_regular) --> [ 'it is not a regular file.' ].
scale_why(no_permission) --> [ 'permission denied.' ].
scale_why(duplicate_key(K)) --> [ 'malformed JSON (the key "~w" appears twice in one object).'-[K] ].
scale_why(too_large(Top, Limit)) -->
    [ 'its top count ~D is above the limit of ~D (tables, figures and plans grow with the number of counts).'-[Top, Limit] ].
scale_why(not_utf8) --> [ 'it is not valid UTF-8 text.' ].
scale_why(json(What)) --> [ 'malformed JSON (~w).'-[What] ].
scale_why(missing_qualities) --> [ 'expected an object with a "qualities" list.' ].
scale_why(bad_quality_entry(D)) -->
    [ 'each quality needs "name", "min" and "max" (got ~q).'-[D] ].
scale_why(bad_name(N)) --> [ 'quality name ~q must be a lower-case word.'-[N] ].
scale_why(too_few_qualities) --> [ 'it needs at least two qualities.' ].
scale_why(duplicate_names(Ns)) --> [ 'quality names repeat (~w).'-[Ns] ].
scale_why(not_integer(N)) --> [ 'the interval of ~w must have integer bounds.'-[N] ].
scale_why(gap(N, E, L)) -->
    [ 'the interval of ~w starts at ~w, expected ~w (intervals must be contiguous from 0).'-[N, L, E] ].
scale_why(empty_interval(N, L, H)) --> [ 'the interval of ~w (~w..~w) is empty.'-[N, L, H] ].

paper_why(no_zero) --> [ 'its first quality must be exactly {0}.' ].
paper_why(unequal) --> [ 'its qualities above zero must have equal widths.' ].
