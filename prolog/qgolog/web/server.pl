:- module(qgolog_web_server,
          [ web_server_start/2,         % +Options, -Port
            web_server_stop/1,          % +Port
            web_root/1                  % -Dir
          ]).

/** <module> The web explorer's HTTP server

SWI-Prolog's own HTTP server (library(http/thread_httpd)) serves the static
page from `web/` and the JSON API under `/api/` (docs/WEB.md):

    POST /api/solve            the solve result (as `qgolog solve --format json`)
    GET  /api/beliefs?count=N  Table 1 for a column first seen with N blocks
    GET  /api/scales           the known scales
    GET  /api/tree?...         the tree of situations (JSON, or SVG with format=svg)
    GET  /api/figure/membership.svg?scale=NAME   the membership functions

Handlers are thin: read the parameters or the JSON body, call a predicate of
library(qgolog/web/api), reply with its dict.  Every error is a JSON object
`{"error": Message}` with a 4xx status for bad input (413 for a body over
1 MB, 404 for an unknown route), 503 when a request exceeds the time
limit.  The server binds 127.0.0.1 unless told otherwise.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(http/thread_httpd)).
:- use_module(library(http/http_dispatch)).
:- use_module(library(http/http_json)).
:- use_module(library(http/http_stream), [stream_range_open/3]).
:- use_module(library(utf8), [utf8_codes//1]).
:- use_module(library(http/http_files)).
:- use_module(library(http/http_parameters)).
:- use_module(library(http/json)).
:- use_module(library(time)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/json_text)).
:- use_module(library(qgolog/web/api)).
:- use_module(library(qgolog/figures/membership)).
:- use_module(library(qgolog/figures/tree_figure)).

max_body_bytes(1048576).

%!  web_root(-Dir) is det.
%
%   The project's top directory (holding `web/` and `scales/`).

web_root(Dir) :-
    module_property(qgolog_web_server, file(File)),
    file_directory_name(File, WebLib),
    file_directory_name(WebLib, QGologLib),
    file_directory_name(QGologLib, Prolog),
    file_directory_name(Prolog, Dir).

%!  web_server_start(+Options:list, -Port:integer) is det.
%
%   Start the server.  Options:
%
%     - port(+P): the port (default 8080; 0 picks a free port)
%     - host(+H): the address to bind (default '127.0.0.1')
%     - time_limit(+Seconds): the limit of one request (default 10)
%     - workers(+N): worker threads (default 4)
%
%   Port is the port actually bound.

web_server_start(Options, Port) :-
    option(port(Port0), Options, 8080),
    option(host(Host), Options, '127.0.0.1'),
    option(time_limit(Limit), Options, 10),
    option(workers(Workers), Options, 4),
    must_be(nonneg, Port0),
    must_be(atom, Host),
    must_be(number, Limit),
    (   Limit > 0
    ->  true
    ;   domain_error(positive_time_limit, Limit)
    ),
    register_handlers,
    (   Port0 =:= 0
    ->  true
    ;   Port = Port0
    ),
    web_root(Top),
    directory_file_path(Top, scales, ScaleDir),
    http_server(web_dispatch(ctx(Limit, ScaleDir)),
                [port(Host:Port), workers(Workers)]).

%   Each server has its own settings (time limit, scale folder), handed to
%   the handlers of its requests in a global variable of the worker thread.
:- public web_dispatch/2.
web_dispatch(Ctx, Request) :-
    b_setval(web_ctx, Ctx),
    http_dispatch(Request).

request_ctx(Ctx) :-
    b_getval(web_ctx, Ctx).

%!  web_server_stop(+Port) is det.

web_server_stop(Port) :-
    http_stop_server(Port, []).

register_handlers :-
    web_root(Top),
    directory_file_path(Top, web, Web),
    http_handler(root(api/solve), solve_handler, [id(api_solve)]),
    http_handler(root(api/beliefs), beliefs_handler, [id(api_beliefs)]),
    http_handler(root(api/scales), scales_handler, [id(api_scales)]),
    http_handler(root(api/tree), tree_handler, [id(api_tree)]),
    http_handler(root(api/figure/'membership.svg'), membership_handler,
                 [id(api_membership)]),
    http_handler(root(api), not_found_handler, [prefix, id(api_other)]),
    http_handler(root(.), static_handler(Web), [prefix, id(static)]).

%   Compute the reply with call(Goal, Reply) under the time limit, then
%   send it: Reply is json(Dict) or svg(String).  Any error becomes a JSON
%   error reply; nothing is written before the reply is complete.
answer(ctx(Limit, _), Goal) :-
    catch(call_with_time_limit(Limit, call(Goal, Reply)), E, true),
    (   var(E)
    ->  send_reply(Reply)
    ;   E == time_limit_exceeded
    ->  error_json(time_limit_exceeded(Limit), Status, JSON),
        reply_json_dict(JSON, [status(Status)])
    ;   E = http_json_error(Status, Message)
    ->  reply_error(Status, Message)
    ;   E = http_reply(_)
    ->  throw(E)
    ;   error_json(E, Status, JSON),
        reply_json_dict(JSON, [status(Status)])
    ).

send_reply(json(Dict)) :-
    reply_json_dict(Dict).
send_reply(svg(SVG)) :-
    format('Content-type: image/svg+xml; charset=UTF-8~n~n'),
    format('~s', [SVG]).

reply_error(Status, Message) :-
    reply_json_dict(_{error:Message}, [status(Status)]).

solve_handler(Request) :-
    request_ctx(Ctx),
    (   memberchk(method(post), Request)
    ->  answer(Ctx, solve_reply(Ctx, Request))
    ;   reply_error(405, "Use POST for /api/solve, with a JSON body.")
    ).

solve_reply(ctx(_, ScaleDir), Request, json(Result)) :-
    read_json_body(Request, Body),
    known_scales(ScaleDir, Scales),
    api_solve(Body, Scales, Result).

%   The JSON body of a request, at most 1 MB.
read_json_body(Request, Dict) :-
    max_body_bytes(Max),
    (   memberchk(content_length(Len), Request)
    ->  true
    ;   throw(error(qgolog(web(no_length)), _))
    ),
    (   Len =< Max
    ->  true
    ;   throw(http_json_error(413, 'The request body is larger than 1 MB.'))
    ),
    memberchk(input(In), Request),
    % Len counts bytes: read exactly Len bytes, then decode them as UTF-8
    % (read_string/3 on In would wait for Len characters).
    setup_call_cleanup(
        stream_range_open(In, Body, [size(Len)]),
        ( set_stream(Body, encoding(octet)),
          read_string(Body, _, Bytes) ),
        close(Body)),
    string_codes(Bytes, ByteCodes),
    (   phrase(utf8_codes(Codes), ByteCodes)
    ->  string_codes(Text, Codes)
    ;   throw(error(qgolog(web(not_utf8)), _))
    ),
    json_text_dict(Text, Dict, Why),
    (   Why == ok
    ->  true
    ;   Why = duplicate_key(Key)
    ->  throw(error(qgolog(web(duplicate_key(Key))), _))
    ;   throw(error(qgolog(web(malformed_json)), _))
    ).

beliefs_handler(Request) :-
    request_ctx(Ctx),
    answer(Ctx, beliefs_reply(Ctx, Request)).

beliefs_reply(ctx(_, ScaleDir), Request, json(Reply)) :-
    query_dict(Request, Params),
    (   get_dict(count, Params, C0)
    ->  count_parameter(count, C0, Count)
    ;   throw(error(qgolog(bad_parameter(count, missing)), _))
    ),
    known_scales(ScaleDir, Scales),
    (   get_dict(scale, Params, Name)
    ->  named_scale(Scales, Name, Scale)
    ;   paper_scale(Scale)
    ),
    api_beliefs(Count, Scale, Reply).

scales_handler(_Request) :-
    request_ctx(Ctx),
    answer(Ctx, scales_reply(Ctx)).

scales_reply(ctx(_, ScaleDir), json(Reply)) :-
    api_scales(ScaleDir, Reply).

tree_handler(Request) :-
    request_ctx(Ctx),
    answer(Ctx, tree_reply(Ctx, Request)).

tree_reply(ctx(_, ScaleDir), Request, Reply) :-
    query_dict(Request, Params0),
    (   del_dict(format, Params0, Format, Params)
    ->  true
    ;   Format = json, Params = Params0
    ),
    known_scales(ScaleDir, Scales),
    api_tree(Params, Scales, Scale, Tree),
    (   Format == svg
    ->  with_output_to(string(SVG), write_tree_svg(current_output, Scale, Tree)),
        Reply = svg(SVG)
    ;   Format == json
    ->  tree_json(Tree, JSON),
        Reply = json(JSON)
    ;   throw(error(qgolog(bad_parameter(format, Format)), _))
    ).

membership_handler(Request) :-
    request_ctx(Ctx),
    answer(Ctx, membership_reply(Ctx, Request)).

membership_reply(ctx(_, ScaleDir), Request, svg(SVG)) :-
    query_dict(Request, Params),
    known_scales(ScaleDir, Scales),
    (   get_dict(scale, Params, Name)
    ->  named_scale(Scales, Name, Scale)
    ;   paper_scale(Scale)
    ),
    with_output_to(string(SVG), write_membership_svg(current_output, Scale)).

%   The query parameters as a dict of atoms; a parameter given twice is
%   bad input.
query_dict(Request, Dict) :-
    (   memberchk(search(Pairs), Request)
    ->  true
    ;   Pairs = []
    ),
    foldl(add_param, Pairs, _{}, Dict).

add_param(Name=Value, D0, D) :-
    atom_string(Key, Name),
    (   get_dict(Key, D0, _)
    ->  throw(error(qgolog(bad_parameter(Key, repeated)), _))
    ;   atom_string(V, Value),
        put_dict(Key, D0, V, D)
    ).

not_found_handler(Request) :-
    memberchk(path(Path), Request),
    format(string(Msg), 'No such API route: ~w (see docs/WEB.md).', [Path]),
    reply_error(404, Msg).

%   Static files of web/: "/" is index.html; no path outside web/.
static_handler(Web, Request) :-
    memberchk(path(Path), Request),
    (   Path == '/'
    ->  Rel = 'index.html'
    ;   atom_concat('/', Rel, Path)
    ),
    (   static_file(Web, Rel, File)
    ->  http_reply_file(File, [unsafe(true), cache(false)], Request)
    ;   format(string(Msg), 'Not found: ~w (see docs/WEB.md).', [Path]),
        reply_error(404, Msg)
    ).

static_file(Web, Rel, File) :-
    atomic_list_concat(Parts, '/', Rel),
    \+ member('..', Parts),
    \+ member('', Parts),
    memberchk(Rel, ['index.html', 'app.js', 'style.css']),
    directory_file_path(Web, Rel, File),
    exists_file(File).

:- multifile prolog:message//1.

prolog:message(error(qgolog(web(no_length)), _)) -->
    [ 'The request has no Content-Length; send the JSON body with a length.' ].
prolog:message(error(qgolog(web(malformed_json)), _)) -->
    [ 'The request body is not well-formed JSON.' ].
prolog:message(error(qgolog(web(not_utf8)), _)) -->
    [ 'The request body is not valid UTF-8.' ].
prolog:message(error(qgolog(web(duplicate_key(Key))), _)) -->
    [ 'The request body is not well-formed JSON: the key "~w" appears twice in one object.'-[Key] ].
